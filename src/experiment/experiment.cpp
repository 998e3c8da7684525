// expands an experiment into its trials; every draw comes from the trial's own seed.
#include "amosclimb/experiment/experiment.hpp"

#include <cstdio>

#include "amosclimb/core/rng.hpp"

namespace amosclimb {
namespace {

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

double uniform(Rng& rng, double range) {
  if (range <= 0) return 0.0;
  return std::uniform_real_distribution<double>(-range, range)(rng);
}

// draws in a fixed order so a trial's randomisation never depends on the options used
std::vector<std::string> randomised_overrides(const Randomization& r, double height, Rng& rng) {
  const double dx = uniform(rng, r.start_distance_m);
  const double dy = uniform(rng, r.lateral_offset_m);
  const double yaw = uniform(rng, r.yaw_deg);
  const double phase = std::uniform_real_distribution<double>(0.0, 360.0)(rng);
  std::vector<std::string> o{"world.step_obstacle.height=" + number(height)};
  if (r.start_distance_m > 0) o.push_back("robot.start.x=" + number(-dx));
  if (r.lateral_offset_m > 0) o.push_back("robot.start.y=" + number(dy));
  if (r.yaw_deg > 0) o.push_back("robot.start.yaw_deg=" + number(yaw));
  if (r.cpg_phase) o.push_back("controller.initial_phase_deg=" + number(phase));
  if (r.sensor_noise > 0) o.push_back("sensors.noise=" + number(r.sensor_noise));
  return o;
}

}  // namespace

std::string TrialSpec::id() const {
  char buf[64];
  std::snprintf(buf, sizeof buf, "h%.3f_t%03d", height_m, trial);
  return buf;
}

std::vector<TrialSpec> expand_trials(const Experiment& e) {
  std::vector<TrialSpec> specs;
  int index = 0;
  for (double h : e.heights) {
    for (int t = 0; t < e.trials; ++t) {
      TrialSpec s;
      s.index = index++;
      s.height_m = h;
      s.trial = t;
      s.seed = trial_seed(e.seed, h, t);
      Rng rng(s.seed ^ 0x5eedULL);
      s.overrides = e.overrides;
      const auto r = randomised_overrides(e.randomize, h, rng);
      s.overrides.insert(s.overrides.end(), r.begin(), r.end());
      specs.push_back(s);
    }
  }
  return specs;
}

}  // namespace amosclimb
