#pragma once
// an experiment: a scenario swept over step heights, many randomised trials per height.
#include <cstdint>
#include <string>
#include <vector>

#include "amosclimb/experiment/scenario.hpp"

namespace amosclimb {

// per-trial randomisation, drawn from each trial's own seed (uniform in +-range)
struct Randomization {
  double start_distance_m = 0.0;  // shifts the start along x
  double lateral_offset_m = 0.0;  // shifts the start along y
  double yaw_deg = 0.0;
  bool cpg_phase = false;     // uniform initial cpg phase in [0, 360) deg
  double sensor_noise = 0.0;  // noise amplitude on every sensor channel (fixed)
};

struct Experiment {
  std::string source;
  std::string name;
  std::string scenario;         // resolved path
  std::vector<double> heights;  // [m]
  int trials = 20;              // per height
  std::uint64_t seed = 1;
  Randomization randomize;
  std::vector<std::string> overrides;  // applied to the scenario (dotted.key=value)
  std::string canonical;               // resolved yaml, for the config hash
};

Experiment load_experiment(const std::string& path);

// one trial of an experiment: its identity, seed and the scenario overrides it runs with
struct TrialSpec {
  int index = 0;  // global, heights outer, trials inner
  double height_m = 0.0;
  int trial = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> overrides;
  std::string id() const;  // "h0.130_t007"
};

std::vector<TrialSpec> expand_trials(const Experiment& e);

struct BaselineRate {
  double height_m = 0.0;
  double rate = 1.0;
};

struct Baseline {
  std::string source;
  double level = 0.05;  // one-sided significance level
  std::vector<BaselineRate> rates;
};

Baseline load_baseline(const std::string& path);

}  // namespace amosclimb
