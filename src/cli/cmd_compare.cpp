// amosclimb compare A B: two runs cell by cell, with newcombe intervals and fisher's test.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/compare.hpp"
#include "commands.hpp"

namespace amosclimb::cli {
namespace {

struct CompareArgs {
  std::string a, b;
  bool json = false;
  double fail_if_worse = 0.0;
};

// a sweep directory or its summary.json
std::string summary_path(const std::string& p) {
  return std::filesystem::is_directory(p) ? p + "/summary.json" : p;
}

int compare(const CompareArgs& a, bool fail_option) {
  if (fail_option && !(a.fail_if_worse > 0 && a.fail_if_worse < 1))
    throw Error("--fail-if-worse: error: the level must be in (0, 1)");
  const std::string pa = summary_path(a.a), pb = summary_path(a.b);
  const Comparison c = compare_summaries(read_summary(pa), read_summary(pb));
  if (c.rows.empty())
    throw Error(pb + ": error: shares no cell with " + pa + " (nothing to compare)");
  std::cout << (a.json ? comparison_json(c) : comparison_table(c, pa, pb));
  if (!fail_option) return 0;
  for (const auto& r : c.rows) {
    if (r.b_worse(a.fail_if_worse)) return 1;
  }
  return 0;
}

}  // namespace

Action add_compare_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("compare", "compare two runs cell by cell (B against A)");
  auto a = std::make_shared<CompareArgs>();
  cmd->add_option("a", a->a, "run A: a sweep directory or its summary.json")->required();
  cmd->add_option("b", a->b, "run B")->required();
  cmd->add_flag("--json", a->json, "print the comparison as JSON");
  auto* fail = cmd->add_option("--fail-if-worse", a->fail_if_worse,
                               "exit 1 when B is worse than A in a cell at this level (two-sided "
                               "Fisher p)");
  return [a, fail] { return compare(*a, fail->count() > 0); };
}

}  // namespace amosclimb::cli
