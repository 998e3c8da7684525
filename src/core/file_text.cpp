#include "amosclimb/core/file_text.hpp"

#include <filesystem>
#include <fstream>

#include "amosclimb/core/error.hpp"

namespace amosclimb {
namespace {

std::string size_text(std::size_t bytes) {
  if (bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

}  // namespace

std::string read_file_bounded(const std::string& path, const std::string& kind,
                              std::size_t max_bytes, const std::string& too_large_why) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Error(located(path, 0, "cannot open " + kind + ": it is a directory"));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(located(path, 0, "cannot open " + kind));
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)
      throw Error(
          located(path, 0, "is larger than " + size_text(max_bytes) + " (" + too_large_why + ")"));
  }
  return text;
}

}  // namespace amosclimb
