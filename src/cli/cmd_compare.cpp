// amosclimb compare A B: two runs cell by cell (what differs between them, rates with newcombe
// intervals and fisher's test, times to climb with a rank test); compare DIR --by KEY: the
// levels of one key within a sweep.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/compare.hpp"
#include "amosclimb/experiment/sweep.hpp"
#include "commands.hpp"

namespace amosclimb::cli {
namespace {

namespace fs = std::filesystem;

struct CompareArgs {
  std::string a, b;
  std::string by;
  bool json = false;
  double fail_if_worse = 0.0;
};

// a sweep directory or its summary.json
std::string summary_path(const std::string& p) {
  return fs::is_directory(p) ? p + "/summary.json" : p;
}

// the trial records of a sweep directory; none for a bare summary.json
std::vector<TrialRecord> records_of(const std::string& p) {
  if (!fs::is_directory(p + "/trials")) return {};
  return read_records({p});
}

bool starts_with_any(const std::string& key, std::initializer_list<const char*> prefixes) {
  for (const char* p : prefixes) {
    const std::string s = p;
    if (key == s || key.rfind(s + ".", 0) == 0 || key.rfind(s + "[", 0) == 0) return true;
  }
  return false;
}

// what a sweep ran: the experiment's keys, each varied key's values and the effective scenario
Values describe_run(const std::string& dir) {
  if (!fs::exists(dir + "/sweep.json"))
    throw Error(dir + " is not a sweep directory (no sweep.json); give sweep directories");
  const SweepMeta meta = read_sweep_meta(dir);
  const Experiment e = load_experiment(meta.experiment, meta.command_line);
  Values d;
  const std::string yaml = e.canonical.substr(0, e.canonical.find("\n# command line:"));
  for (const auto& kv : flatten_yaml(yaml)) {
    if (!starts_with_any(kv.first, {"name", "set", "heights", "vary", "trials"}))
      d.push_back(kv);
  }
  d.emplace_back("trials", std::to_string(e.trials));
  for (const auto& f : e.factors) {
    std::string values;
    for (const auto& v : f.values) values += (values.empty() ? "" : ", ") + v;
    d.emplace_back("vary." + f.key, "[" + values + "]");
  }
  for (const auto& kv : flatten_yaml(effective_scenario_yaml(e.scenario, e.overrides))) {
    bool varied = kv.first == "name";
    for (const auto& f : e.factors) varied = varied || f.key == kv.first;
    if (!varied) d.push_back(kv);
  }
  return d;
}

int compare(const CompareArgs& a, bool fail_option) {
  if (fail_option && !(a.fail_if_worse > 0 && a.fail_if_worse < 1))
    throw Error("--fail-if-worse: error: the level must be in (0, 1)");
  if (a.by.empty() && a.b.empty()) throw Error("compare: error: needs runs A and B, or A --by KEY");
  if (!a.by.empty() && !a.b.empty())
    throw Error("--by " + a.by + ": error: contrasts the levels within one sweep; give one run");
  const std::string pa = summary_path(a.a);
  Comparison c;
  if (!a.by.empty()) {
    c = compare_levels(read_summary(pa), a.by);
    const auto records = records_of(a.a);
    if (!records.empty()) add_times(c, records, records);
  } else {
    const std::string pb = summary_path(a.b);
    c = compare_summaries(read_summary(pa), read_summary(pb));
    if (c.rows.empty())
      throw Error(pb + ": error: shares no cell with " + pa + " (nothing to compare)");
    const auto ra = records_of(a.a), rb = records_of(a.b);
    if (!ra.empty() && !rb.empty()) add_times(c, ra, rb);
    try {
      c.differences = value_differences(describe_run(a.a), describe_run(a.b));
    } catch (const Error& e) {
      c.differences = {std::string("unknown: ") + e.what()};
    }
  }
  add_sample_size_warnings(c, fail_option ? a.fail_if_worse : 0.05);
  std::cout << (a.json ? comparison_json(c) : comparison_table(c, pa, summary_path(a.b)));
  if (!fail_option) return 0;
  for (const auto& r : c.rows) {
    if (r.b_worse(a.fail_if_worse)) return 1;
  }
  return 0;
}

}  // namespace

Action add_compare_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "compare", "compare two runs cell by cell (B against A), or the levels of one key in a sweep");
  auto a = std::make_shared<CompareArgs>();
  cmd->add_option("a", a->a, "run A: a sweep directory or its summary.json")->required();
  cmd->add_option("b", a->b, "run B (not with --by)");
  cmd->add_option("--by", a->by,
                  "contrast the levels of this varied key within run A (each against the first)");
  cmd->add_flag("--json", a->json, "print the comparison as JSON");
  auto* fail = cmd->add_option("--fail-if-worse", a->fail_if_worse,
                               "exit 1 when B is worse than A in a cell at this level (two-sided "
                               "Fisher p)");
  return [a, fail] { return compare(*a, fail->count() > 0); };
}

}  // namespace amosclimb::cli
