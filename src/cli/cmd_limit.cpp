// amosclimb limit EXPERIMENT: the highest step the robot climbs, by an adaptive search.
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/limit.hpp"
#include "amosclimb/experiment/report.hpp"
#include "amosclimb/experiment/sweep.hpp"
#include "amosclimb/model/urdf_loader.hpp"
#include "commands.hpp"
#include "limit_search.hpp"
#include "results_io.hpp"

namespace amosclimb::cli {
namespace {

struct LimitArgs {
  std::string experiment;
  std::string out;
  std::string targets = "0.5,0.95";
  int jobs = 0;
  bool quiet = false;
};

std::vector<double> parse_targets(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    char* end = nullptr;
    const double t = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !(t > 0 && t < 1))
      throw Error("--target " + text + ": error: each target must be a rate in (0, 1)");
    out.push_back(t);
  }
  if (out.empty()) throw Error("--target: error: needs at least one rate");
  return out;
}

// runs one batch through the sweep's worker pool; trial indices count per height
class LimitRunner {
 public:
  LimitRunner(const Experiment& e, SweepOptions o) : e_(e), o_(std::move(o)) {}

  std::vector<bool> operator()(const std::vector<double>& heights) {
    std::vector<TrialSpec> specs;
    for (double h : heights) {
      const Cell cell = make_cell(e_, {{kHeightKey, number_text(h)}});
      specs.push_back(make_trial(e_, cell, next_trial_[cell.label]++, index_++));
    }
    const SweepReport report = run_trials(e_, specs, o_);
    if (!report.missing.empty())
      throw Error("limit: error: " + report.missing.front() +
                  " has no record (its worker was stopped from outside)");
    o_.resume = true;  // later rounds add to the same directory
    std::map<std::string, bool> ok;
    for (const auto& r : read_records({o_.out_dir})) ok[r.id] = is_success(r.result.outcome);
    std::vector<bool> out;
    for (const auto& s : specs) out.push_back(ok[s.id()]);
    return out;
  }

 private:
  const Experiment& e_;
  SweepOptions o_;
  std::map<std::string, int> next_trial_;
  int index_ = 0;
};

std::string cm(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f cm", m * 100);
  return buf;
}

void print_result(const LimitResult& r, const Experiment& e, double leg) {
  std::printf("limit of %s: %d trials in %d rounds (%s)\n", e.name.c_str(), r.trials, r.rounds,
              r.note.c_str());
  if (r.estimates.empty()) std::printf("  no falling success curve within the search range\n");
  for (const auto& est : r.estimates) {
    std::printf("  h%-3.0f %s  95 %% [%s, %s]  = %.1f %% of the leg length [%.1f, %.1f]\n",
                100 * est.target, cm(est.height_m).c_str(), cm(est.interval.lo).c_str(),
                cm(est.interval.hi).c_str(), 100 * est.height_m / leg, 100 * est.interval.lo / leg,
                100 * est.interval.hi / leg);
  }
  const int grid = static_cast<int>(std::floor((e.limit.hi_m - e.limit.lo_m) * 100 + 1e-9)) + 1;
  std::printf("  a 1 cm grid over %s..%s with 20 trials per height would spend %d trials\n",
              cm(e.limit.lo_m).c_str(), cm(e.limit.hi_m).c_str(), grid * 20);
  if (!e.reference) return;
  std::printf("climbed height in %% of leg length (%s):\n", e.reference->label.c_str());
  for (const auto& est : r.estimates)
    std::printf("  %-34s %5.1f %%\n", ("amosclimb h" + number_text(100 * est.target)).c_str(),
                100 * est.height_m / leg);
  for (const auto& [robot, ratio] : e.reference->robots)
    std::printf("  %-34s %5.1f %%\n", robot.c_str(), 100 * ratio);
}

}  // namespace

LimitResult run_limit_search(const Experiment& e, const SweepOptions& o,
                             const std::vector<double>& targets) {
  LimitRunner runner(e, o);
  return search_limit(e.limit, targets, std::ref(runner));
}

namespace {

int limit(const LimitArgs& a) {
  const auto targets = parse_targets(a.targets);
  const Experiment e = load_experiment(a.experiment);
  for (const auto& f : e.factors) {
    if (f.key == kHeightKey) continue;
    throw Error(located(
        e.source, 0, "limit searches the height: vary '" + f.key + "' in a separate experiment"));
  }
  SweepOptions o;
  o.out_dir = a.out.empty() ? "out/" + e.name : a.out;
  o.out_given = !a.out.empty();
  o.jobs = a.jobs;
  o.progress = !a.quiet;
  const Scenario s = load_scenario(e.scenario, e.overrides);
  const double leg = mean_leg_length(load_urdf(s.robot.urdf));
  const LimitResult r = run_limit_search(e, o, targets);
  write_atomically(o.out_dir + "/limit.json", limit_result_json(r, leg));
  Experiment by_height = e;  // the summary's cells are the heights the search visited
  by_height.factors = {Factor{kHeightKey, {}, {}, {}}};
  finish_summary({o.out_dir}, o.out_dir, by_height, a.quiet, true);
  if (a.quiet) return 0;
  print_result(r, e, leg);
  std::cout << "limit: " << o.out_dir << "/limit.json\n";
  return 0;
}

}  // namespace

Action add_limit_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("limit", "find the highest step climbed (h50, h95) adaptively");
  auto a = std::make_shared<LimitArgs>();
  cmd->add_option("experiment", a->experiment, "the experiment YAML (its limit: settings)")
      ->required();
  cmd->add_option("--target", a->targets, "success rates to locate (default 0.5,0.95)");
  cmd->add_option("--out", a->out, "output directory (default out/NAME)");
  cmd->add_option("--jobs", a->jobs, "parallel trials (default: all cores)");
  cmd->add_flag("--quiet", a->quiet, "print nothing but errors");
  return [a] { return limit(*a); };
}

}  // namespace amosclimb::cli
