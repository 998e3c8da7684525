#pragma once
// shared test helpers: repository paths, running the binary, temporary folders.
#include <string>

namespace amosclimb::test {

std::string source_path(const std::string& relative);
std::string amos2_urdf();
// a fresh empty directory under the build's temp area
std::string temp_dir(const std::string& name);
void write_file(const std::string& path, const std::string& text);
std::string read_file(const std::string& path);

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
// runs the amosclimb binary with the given arguments (a shell-quoted string), with `env`
// ("NAME=value ...") added to its environment
CommandResult run_cli(const std::string& args, const std::string& env = "");

}  // namespace amosclimb::test
