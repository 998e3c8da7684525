#include "results_io.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/sweep.hpp"
#include "install_paths.hpp"

namespace amosclimb::cli {
namespace {

// the last lines of a text, indented (a python traceback ends with what went wrong)
std::string last_lines(const std::string& text, size_t max_lines) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::string out;
  for (size_t i = lines.size() > max_lines ? lines.size() - max_lines : 0; i < lines.size(); ++i)
    out += "  " + lines[i] + "\n";
  return out;
}

// runs argv with no shell: stdout to /dev/null, stderr captured (its first 64 KiB); the exit
// status, or -1 when it could not start
int run_captured(const std::vector<std::string>& argv, std::string& err) {
  int pipe_fd[2];
  if (::pipe2(pipe_fd, O_CLOEXEC) != 0) return -1;
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    if (null < 0 || ::dup2(null, STDOUT_FILENO) < 0 || ::dup2(pipe_fd[1], STDERR_FILENO) < 0)
      _exit(127);
    ::execv(args[0], args.data());
    _exit(127);
  }
  ::close(pipe_fd[1]);
  char buf[4096];
  for (ssize_t n; (n = ::read(pipe_fd[0], buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    if (err.size() < (64u << 10)) err.append(buf, static_cast<size_t>(n));
  }
  ::close(pipe_fd[0]);
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// the python that has debian's matplotlib, else the first python3 on the path
std::string python_path() {
  if (std::filesystem::exists("/usr/bin/python3")) return "/usr/bin/python3";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');) {
    if (!d.empty() && ::access((d + "/python3").c_str(), X_OK) == 0) return d + "/python3";
  }
  return "";
}

}  // namespace

void run_plot(const std::string& script, const std::vector<std::string>& args,
              const std::string& product, bool quiet) {
  const std::string path = scripts_dir() + "/" + script;
  if (!std::filesystem::exists(path)) {
    if (!quiet) std::cerr << "note: no plot (" << path << " is not installed)\n";
    return;
  }
  const std::string python = python_path();
  if (python.empty()) {
    if (!quiet) std::cerr << "note: no plot (python3 is not on the path)\n";
    return;
  }
  std::vector<std::string> argv{python, path};
  argv.insert(argv.end(), args.begin(), args.end());
  std::string err;
  if (run_captured(argv, err) != 0) {
    std::cerr << "note: the plot script " << script << " failed:\n" << last_lines(err, 4);
  } else if (!quiet) {
    std::cout << "plot: " << product << "\n";
  }
}

SweepSummary finish_summary(const std::vector<std::string>& dirs, const std::string& out,
                            const Experiment& e, bool quiet, bool by_height,
                            const std::vector<TrialSpec>* planned,
                            const std::string& planned_hash) {
  const auto records = planned ? planned_records(dirs, *planned, planned_hash) : read_records(dirs);
  if (records.empty()) throw Error(located(dirs.front(), 0, "holds no trial records"));
  const std::string hash = records.front().config_hash;
  for (const auto& r : records) {
    if (r.config_hash != hash) {
      throw Error(located(
          r.id, 0,
          "was made with another configuration (hash " + r.config_hash + " vs " + hash + ")"));
    }
  }
  SweepSummary s = summarize(records, e.name, hash, &e);
  if (by_height) {
    const auto height = [](const CellSummary& c) {
      for (const auto& [k, v] : c.values) {
        if (k == kHeightKey) return std::strtod(v.c_str(), nullptr);
      }
      return 0.0;
    };
    std::stable_sort(s.cells.begin(), s.cells.end(),
                     [&](const auto& a, const auto& b) { return height(a) < height(b); });
  }
  write_results(s, records, out);
  if (!quiet) {
    std::cout << summary_table(s);
    std::cout << "summary: " << out << "/summary.json\n";
  }
  run_plot("plot_sweep.py", {out}, out + "/success_rate.png", quiet);
  return s;
}

}  // namespace amosclimb::cli
