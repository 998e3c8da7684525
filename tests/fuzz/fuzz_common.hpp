#pragma once
// shared by the libfuzzer targets: the input as text, and as a file for the readers that take
// paths. a setup error (amosclimb::Error) is the expected answer to bad input; anything else
// (a crash, a sanitizer report, another exception) is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

namespace amosclimb::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// the input written to a file of this process (overwritten by the next input)
inline std::string as_file(const std::uint8_t* data, std::size_t size, const char* suffix) {
  const std::string path = "/tmp/amosclimb_fuzz_" + std::to_string(::getpid()) + suffix;
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), size);
  return path;
}

}  // namespace amosclimb::fuzz
