#include "replay.hpp"

#include <algorithm>
#include <cstdio>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/experiment.hpp"

namespace amosclimb::cli {

Replay prepare_replay(const std::string& dir, const std::string& trial) {
  if (trial.empty()) throw Error("--from: error: needs --trial ID");
  const SweepMeta meta = read_sweep_meta(dir);
  const auto records = read_records({dir});
  const auto it =
      std::find_if(records.begin(), records.end(), [&](const auto& r) { return r.id == trial; });
  if (it == records.end()) throw Error(located(dir, 0, "has no trial '" + trial + "'"));
  const Experiment e = load_experiment(meta.experiment, meta.command_line);
  const std::string hash = experiment_hash(e);
  if (hash != it->config_hash) {
    throw Error(located(dir, 0,
                        "the experiment, scenario or URDF changed since the sweep (hash " + hash +
                            ", recorded " + it->config_hash + ")"));
  }
  return Replay{make_cell(e, it->cell).scenario, it->overrides, it->seed, *it};
}

std::string cell_name(const Scenario& s, const std::vector<std::string>& sets,
                      const std::optional<Replay>& replay) {
  if (replay) return replay->record.id;
  std::string name;
  if (s.step) {
    char h[32];
    std::snprintf(h, sizeof h, "h%.3f", s.step->height);
    name = h;
  }
  for (const auto& set : sets) {
    const std::string key = set.substr(0, set.find('='));
    if (key == "world.step_obstacle.height" || key == "duration") continue;
    name += (name.empty() ? "" : " ") + set;
  }
  return name.empty() ? s.name : name;
}

}  // namespace amosclimb::cli
