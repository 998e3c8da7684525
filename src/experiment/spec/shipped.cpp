#include "amosclimb/experiment/shipped.hpp"

#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace amosclimb {
namespace {

std::string& given_dir() {
  static std::string dir;
  return dir;
}

}  // namespace

std::string data_dir() {
  if (const char* v = std::getenv("AMOSCLIMB_DATA_DIR"); v && *v) return v;
  if (!given_dir().empty()) return given_dir();
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path bin = ec ? fs::path(".") : exe.parent_path();
  return (bin / ".." / "share" / "amosclimb").lexically_normal().string();
}

void set_data_dir(const std::string& dir) {
  given_dir() = dir;
}

std::string shipped_path(const std::string& name, const std::string& kind) {
  std::error_code ec;
  if (name.empty() || fs::exists(name, ec) || name.find('/') != std::string::npos) return name;
  const fs::path base = fs::path(data_dir()) / kind;
  for (const fs::path& p : {base / name, base / (name + ".yaml")}) {
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return name;
}

}  // namespace amosclimb
