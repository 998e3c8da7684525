// the trial's frame hook: frame k at simulated time k / fps, round(duration * fps) of them.
#include <gtest/gtest.h>

#include <cmath>

#include "amosclimb/experiment/scenario.hpp"
#include "amosclimb/experiment/trial.hpp"
#include "amosclimb/model/urdf_loader.hpp"
#include "amosclimb/world/world.hpp"
#include "test_paths.hpp"

namespace amosclimb {
namespace {

class FrameTiming : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(FrameTiming, FullLengthTrialGetsRoundDurationTimesFps) {
  const auto [duration, fps] = GetParam();
  const Scenario s = load_scenario(test::source_path("scenarios/stand.yaml"),
                                   {"duration=" + std::to_string(duration)});
  const RobotModel model = load_urdf(s.robot.urdf);
  std::vector<double> times;
  TrialHooks hooks;
  hooks.frame_interval_s = 1.0 / fps;
  hooks.on_frame = [&](const World& w) { times.push_back(w.time()); };
  run_trial(model, s, 1, hooks);
  ASSERT_EQ(static_cast<long>(times.size()), std::lround(duration * fps));
  // each frame shows the first physics state at or after its time
  for (size_t k = 0; k < times.size(); ++k) {
    EXPECT_GE(times[k] + 1e-9, k / fps) << "frame " << k;
    EXPECT_LT(times[k], k / fps + s.world.dt + 1e-9) << "frame " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Rates, FrameTiming,
                         ::testing::Values(std::make_pair(1.0, 10.0), std::make_pair(1.0, 30.0),
                                           std::make_pair(0.5, 7.0), std::make_pair(0.96, 10.0),
                                           std::make_pair(0.3, 60.0), std::make_pair(0.3, 300.0)));

}  // namespace
}  // namespace amosclimb
