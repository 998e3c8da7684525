#include "replay.hpp"

#include <algorithm>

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
  const Experiment e = load_experiment(meta.experiment);
  const std::string hash = experiment_hash(e);
  if (hash != it->config_hash) {
    throw Error(located(dir, 0,
                        "the experiment, scenario or URDF changed since the sweep (hash " + hash +
                            ", recorded " + it->config_hash + ")"));
  }
  return Replay{make_cell(e, it->cell).scenario, it->overrides, it->seed, *it};
}

}  // namespace amosclimb::cli
