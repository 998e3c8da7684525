#include "test_paths.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace amosclimb::test {

std::string source_path(const std::string& relative) {
  return std::string(AMOSCLIMB_SOURCE_DIR) + "/" + relative;
}

std::string amos2_urdf() {
  return source_path("models/amos2/amos2.urdf");
}

// one checkout's tests never share a folder with another checkout's running at the same time
std::string temp_dir(const std::string& name) {
  const std::string checkout =
      std::to_string(std::hash<std::string>{}(AMOSCLIMB_SOURCE_DIR) % 100000);
  const auto dir =
      std::filesystem::temp_directory_path() / ("amosclimb_test_" + checkout + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CommandResult run_cli(const std::string& args, const std::string& env) {
  static int counter = 0;
  const std::string base =
      temp_dir("cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string out = base + "/out.txt", err = base + "/err.txt";
  const std::string cmd = (env.empty() ? "" : env + " ") + std::string(AMOSCLIMB_BINARY) + " " +
                          args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  std::filesystem::remove_all(base);
  return r;
}

}  // namespace amosclimb::test
