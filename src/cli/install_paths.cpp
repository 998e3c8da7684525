#include "install_paths.hpp"

#include <cstdlib>
#include <filesystem>

namespace amosclimb::cli {
namespace {

std::string from_env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

}  // namespace

std::string executable_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? "." : exe.parent_path().string();
}

std::string scripts_dir() {
  const auto dir =
      std::filesystem::path(executable_dir()) / ".." / "share" / "amosclimb" / "scripts";
  return from_env_or("AMOSCLIMB_SCRIPTS_DIR", dir.lexically_normal().string());
}

std::string render_module() {
  const auto path = std::filesystem::path(executable_dir()) / ".." / "lib" / "amosclimb" /
                    "libamosclimb_render.so";
  return from_env_or("AMOSCLIMB_RENDER_MODULE", path.lexically_normal().string());
}

}  // namespace amosclimb::cli
