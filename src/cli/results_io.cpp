#include "results_io.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/sweep.hpp"
#include "install_paths.hpp"

namespace amosclimb::cli {
namespace {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string first_lines(const std::string& path, int max_lines) {
  std::ifstream in(path);
  std::string line, text;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  // the last lines of a python traceback say what went wrong
  const size_t from = lines.size() > static_cast<size_t>(max_lines) ? lines.size() - max_lines : 0;
  for (size_t i = from; i < lines.size(); ++i) text += "  " + lines[i] + "\n";
  return text;
}

}  // namespace

void run_plot(const std::string& script, const std::vector<std::string>& args,
              const std::string& product, bool quiet) {
  const std::string path = scripts_dir() + "/" + script;
  if (!std::filesystem::exists(path)) {
    if (!quiet) std::cerr << "note: no plot (" << path << " is not installed)\n";
    return;
  }
  // debian's python3-matplotlib belongs to /usr/bin/python3, which may not be first on the path
  const std::string python =
      std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string err = std::filesystem::temp_directory_path() /
                          ("amosclimb_plot_" + std::to_string(::getpid()) + ".err");
  std::string cmd = python + " " + quoted(path);
  for (const auto& a : args) cmd += " " + quoted(a);
  cmd += " >/dev/null 2>" + quoted(err);
  const int status = std::system(cmd.c_str());
  if (status != 0) {
    std::cerr << "note: the plot script " << script << " failed:\n" << first_lines(err, 4);
  } else if (!quiet) {
    std::cout << "plot: " << product << "\n";
  }
  std::filesystem::remove(err);
}

SweepSummary finish_summary(const std::vector<std::string>& dirs, const std::string& out,
                            const Experiment& e, bool quiet, bool by_height) {
  const auto records = read_records(dirs);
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
