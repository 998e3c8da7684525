#pragma once
// reading an input file whole, with a size bound, so a huge or endless file is an error.
#include <cstddef>
#include <string>

namespace amosclimb {

// throws Error "PATH: error: cannot read KIND: it is a FIFO, not a regular file" for a fifo,
// device or socket (and "cannot open KIND: it is a directory"); a missing path passes
void check_regular_file(const std::string& path, const std::string& kind);

// the file's bytes; throws Error "PATH: error: cannot open KIND" or "PATH: error: is larger
// than LIMIT (TOO_LARGE_WHY)" once more than max_bytes were read
std::string read_file_bounded(const std::string& path, const std::string& kind,
                              std::size_t max_bytes, const std::string& too_large_why);

// why a name that becomes a file or directory name in the output is refused, or "": empty,
// over 255 bytes, a '/', a '..', a leading '-' or a protocol prefix ("pipe:", "file:")
std::string output_name_problem(const std::string& name);
// "pipe:x", "file:x", "http://x": a prefix ffmpeg and the like read as a protocol
bool has_protocol_prefix(const std::string& path);

}  // namespace amosclimb
