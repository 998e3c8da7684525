#pragma once
// shared by the trial targets: a checked scenario run for a few physics steps of one engine.
#include <chrono>
#include <string>
#include <vector>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/scenario.hpp"
#include "amosclimb/experiment/trial.hpp"
#include "amosclimb/model/urdf_loader.hpp"
#include "amosclimb/world/world.hpp"
#include "fuzz_common.hpp"

namespace amosclimb::fuzz {

// at most this many physics steps and this much wall time per input
constexpr int kMaxSteps = 200;
constexpr double kMaxWallSeconds = 2.0;

// the scenario text with the shipped robot and a duration of kMaxSteps steps of its own dt
inline void run_scenario_steps(const std::uint8_t* data, std::size_t size, const char* engine) {
  static const RobotModel model = load_urdf(AMOSCLIMB_SOURCE_DIR "/models/amos2/amos2.urdf");
  const std::string path = AMOSCLIMB_SOURCE_DIR "/scenarios/fuzz.yaml";
  std::vector<std::string> sets{
      std::string("robot.urdf=") + AMOSCLIMB_SOURCE_DIR + "/models/amos2/amos2.urdf",
      std::string("world.engine=") + engine};
  try {
    Scenario s = parse_scenario(text(data, size), path, sets);
    s.duration = std::min(s.duration, kMaxSteps * s.world.dt);
    TrialHooks hooks;
    hooks.max_wall_s = kMaxWallSeconds;
    run_trial(model, s, 1, hooks);
  } catch (const Error&) {
  }
}

}  // namespace amosclimb::fuzz
