// the paper's fig. 5 sequence, checked on the trace of a 13 cm climb.
#include <gtest/gtest.h>

#include <cmath>

#include "amosclimb/experiment/trial.hpp"
#include "amosclimb/model/urdf_loader.hpp"
#include "test_paths.hpp"

namespace amosclimb {
namespace {

struct ClimbTrace {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  TrialResult result;
  int col(const std::string& n) const {
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == n) return static_cast<int>(i);
    }
    throw std::runtime_error("no column " + n);
  }
  double at(size_t row, const std::string& n) const { return rows[row][col(n)]; }
  // first time a condition holds, or -1
  template <class F>
  double first(F f, size_t from = 0) const {
    for (size_t i = from; i < rows.size(); ++i) {
      if (f(i)) return at(i, "time");
    }
    return -1;
  }
  size_t row_at(double t) const {
    for (size_t i = 0; i < rows.size(); ++i) {
      if (at(i, "time") >= t) return i;
    }
    return rows.size();
  }
};

// the step's edge and top, from the scenario (the controller never sees them)
double kEdge = 0.0, kHeight = 0.0;

const ClimbTrace& climb() {
  static const ClimbTrace trace = [] {
    ClimbTrace t;
    const RobotModel m = load_urdf(test::amos2_urdf());
    const Scenario s = load_scenario(test::source_path("scenarios/step_13cm.yaml"));
    kEdge = s.step->distance;
    kHeight = s.step->height;
    t.names = trace_columns(s);
    TrialHooks hooks;
    hooks.want_signals = true;
    hooks.on_control = [&](const World&, const std::vector<double>& row) { t.rows.push_back(row); };
    t.result = run_trial(m, s, 1, hooks);
    return t;
  }();
  return trace;
}

bool on_top(const ClimbTrace& t, size_t i, const std::string& leg) {
  return t.at(i, "foot_x_" + leg) > kEdge && t.at(i, "foot_z_" + leg) > kHeight;
}

TEST(Climb13cm, ClimbsWithinTheServoLimits) {
  const auto& t = climb();
  EXPECT_EQ(t.result.outcome, Outcome::kClimbed) << t.result.message;
  EXPECT_LE(t.result.max_torque_ratio, 1.0 + 1e-9);
  EXPECT_GT(t.result.com_elevation_m, 0.10);
}

TEST(Climb13cm, UsDetectionPrecedesLeaningUpWhichPrecedesTheFrontFeetOnTop) {
  const auto& t = climb();
  const double us = t.first([&](size_t i) { return t.at(i, "us_pre") > 0.5; });
  const double lean = t.first([&](size_t i) { return t.at(i, "sigma_bj") > 0.1; });
  const double front = t.first([&](size_t i) { return on_top(t, i, "L1") && on_top(t, i, "R1"); });
  ASSERT_GT(us, 0);
  ASSERT_GT(lean, 0);
  ASSERT_GT(front, 0);
  EXPECT_LE(us, lean);
  EXPECT_LT(lean, front);
}

TEST(Climb13cm, BodySubstrateAngleRisesBeforeTheFrontFeetReachTheTop) {
  const auto& t = climb();
  const double front = t.first([&](size_t i) { return on_top(t, i, "L1") || on_top(t, i, "R1"); });
  double max_before = -90;
  for (size_t i = 0; i < t.row_at(front); ++i)
    max_before = std::max(max_before, t.at(i, "body_angle_deg"));
  EXPECT_GT(max_before, 3.0);  // rearing: the nose rises (flat walking stays within 1 deg)
}

TEST(Climb13cm, SearchingReflexActsWhileAFrontLegLacksContact) {
  const auto& t = climb();
  const double searching = t.first([&](size_t i) {
    return (t.at(i, "fc_L1") > 0 && t.at(i, "L1_delta_star") > 4) ||
           (t.at(i, "fc_R1") > 0 && t.at(i, "R1_delta_star") > 4);
  });
  EXPECT_GT(searching, 0);
}

TEST(Climb13cm, ElevatorLiftsALegThatHitsTheEdgeInSwing) {
  const auto& t = climb();
  bool lifted = false;
  for (size_t i = 0; i + 2 < t.rows.size() && !lifted; ++i) {
    for (const char* leg : {"L1", "R1", "L2", "R2", "L3", "R3"}) {
      const std::string l = leg;
      if (t.at(i, l + "_swing") > 0.5 && t.at(i, l + "_sigma_e") > 0.5 &&
          t.at(i + 2, "target_" + l + "_FTi") > t.at(i, "target_" + l + "_FTi")) {
        lifted = true;
      }
    }
  }
  EXPECT_TRUE(lifted);
}

TEST(Climb13cm, BodyFlexionAfterTheMiddleLegsAreOnTopThenNormal) {
  const auto& t = climb();
  const double middle = t.first([&](size_t i) { return on_top(t, i, "L2") || on_top(t, i, "R2"); });
  ASSERT_GT(middle, 0);
  const double flexion =
      t.first([&](size_t i) { return t.at(i, "sigma_bj") < -0.05; }, t.row_at(middle));
  EXPECT_GT(flexion, middle);
  EXPECT_LT(std::abs(t.at(t.rows.size() - 1, "sigma_bj")), 0.15);
}

}  // namespace
}  // namespace amosclimb
