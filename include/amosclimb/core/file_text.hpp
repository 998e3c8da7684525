#pragma once
// reading an input file whole, with a size bound, so a huge or endless file is an error.
#include <cstddef>
#include <string>

namespace amosclimb {

// the file's bytes; throws Error "PATH: error: cannot open KIND" or "PATH: error: is larger
// than LIMIT (TOO_LARGE_WHY)" once more than max_bytes were read
std::string read_file_bounded(const std::string& path, const std::string& kind,
                              std::size_t max_bytes, const std::string& too_large_why);

}  // namespace amosclimb
