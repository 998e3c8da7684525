// amosclimb run SCENARIO.yaml: one trial, a summary or json, optionally a csv trace.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/experiment.hpp"
#include "amosclimb/experiment/report.hpp"
#include "amosclimb/experiment/sweep.hpp"
#include "amosclimb/experiment/trace.hpp"
#include "amosclimb/experiment/trial.hpp"
#include "amosclimb/model/urdf_loader.hpp"
#include "commands.hpp"
#include "replay.hpp"
#include "yaml_text.hpp"

namespace amosclimb::cli {
namespace {

struct RunOptions {
  std::string scenario;
  std::string from;   // a sweep directory
  std::string trial;  // a trial id in it
  std::string seed = "1";
  bool json = false;
  std::string trace;
  std::vector<std::string> sets;
  std::optional<double> height;
  double max_wall = 0.0;
};

void print_replay(const TrialRecord& rec, const TrialResult& r) {
  const bool same_outcome = rec.result.outcome == r.outcome;
  const bool same_pose = rec.result.final_pose == r.final_pose;
  std::cout << "replay of " << rec.id << ": outcome " << to_string(r.outcome) << " (recorded "
            << to_string(rec.result.outcome) << "), final pose "
            << (same_pose ? "identical" : "DIFFERENT") << "\n";
  if (!same_outcome || !same_pose)
    throw Error("replay of " + rec.id + ": error: did not reproduce the record");
}

int run(const RunOptions& o) {
  std::vector<std::string> sets = o.sets;
  std::string scenario_path = o.scenario;
  std::uint64_t seed = parse_seed("--seed", o.seed);
  std::optional<Replay> replay;
  if (!o.from.empty()) {
    replay = prepare_replay(o.from, o.trial);
    scenario_path = replay->scenario;
    sets.insert(sets.begin(), replay->sets.begin(), replay->sets.end());
    seed = replay->seed;
  }
  if (scenario_path.empty())
    throw Error("run: error: needs a SCENARIO.yaml or --from DIR --trial ID");
  if (o.height) sets.push_back("world.step_obstacle.height=" + exact(*o.height));
  const Scenario scenario = load_scenario(scenario_path, sets);
  const RobotModel model = load_urdf(scenario.robot.urdf);
  std::unique_ptr<TraceWriter> trace;
  TrialHooks hooks;
  if (!(o.max_wall >= 0)) throw Error("--max-wall: error: must not be negative");
  hooks.max_wall_s = o.max_wall;
  if (!o.trace.empty()) {
    trace = std::make_unique<TraceWriter>(o.trace, trace_columns(scenario));
    hooks.want_signals = true;
    hooks.on_control = [&](const World&, const std::vector<double>& row) { trace->write(row); };
  }
  const TrialResult r = run_trial(model, scenario, seed, hooks);
  if (trace) trace->close();
  if (replay) print_replay(replay->record, r);
  if (o.json) {
    std::cout << trial_result_json(r, scenario.name) << "\n";
  } else {
    std::cout << cell_name(scenario, o.sets, replay) << ": " << to_string(r.outcome) << " after "
              << r.sim_time_s
              << " s (seed " << r.seed << "), real-time factor " << r.real_time_factor
              << ", max torque ratio " << r.max_torque_ratio << " (" << r.max_torque_joint << ")\n";
    if (!r.message.empty()) std::cout << "  " << r.message << "\n";
  }
  return 0;
}

}  // namespace

Action add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "run one scenario");
  auto o = std::make_shared<RunOptions>();
  auto height = std::make_shared<double>(0.0);
  cmd->add_option("scenario", o->scenario, "the scenario YAML");
  cmd->add_option("--from", o->from, "replay a trial of this sweep directory");
  cmd->add_option("--trial", o->trial, "the trial id to replay (e.g. h0.130_t007)");
  cmd->add_option("--seed", o->seed, "trial seed");
  cmd->add_flag("--json", o->json, "print the result as JSON");
  cmd->add_option("--trace", o->trace, "write a CSV trace, one row per control step");
  cmd->add_option("--max-wall", o->max_wall,
                  "wall-clock guard [s]: past it the trial ends as a timeout (0: none)");
  cmd->add_option("--set", o->sets, "override a scenario value: dotted.key=value")
      ->allow_extra_args(false);
  auto* h = cmd->add_option("--height", *height, "step height [m]");
  return [o, height, h] {
    if (h->count()) {
      if (!(*height > 0 && *height <= 1.0))
        throw Error("--height: error: must be a positive number of metres, at most 1");
      o->height = *height;
    }
    return run(*o);
  };
}

}  // namespace amosclimb::cli
