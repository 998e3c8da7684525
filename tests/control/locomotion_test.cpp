#include "amosclimb/control/locomotion.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "amosclimb/control/vrn.hpp"

namespace amosclimb {
namespace {

// control steps at which a leg's swing starts
std::vector<int> swing_starts(Locomotion& nlc, int leg, int steps) {
  std::vector<int> starts;
  bool was = nlc.legs()[leg].swing;
  for (int t = 0; t < steps; ++t) {
    const bool now = nlc.step()[leg].swing;
    if (now && !was) starts.push_back(t);
    was = now;
  }
  return starts;
}

TEST(Locomotion, DelayLineLagsSuccessiveLegsBy16Steps) {
  const LocomotionConfig c = gait_defaults(Gait::kWave);
  // right hind, right middle, right front, left hind, left middle, left front
  const int order[] = {kR3, kR2, kR1, kL3, kL2, kL1};
  std::vector<std::vector<int>> starts;
  for (int leg : order) {
    Locomotion nlc(c);
    starts.push_back(swing_starts(nlc, leg, 400));
  }
  for (int k = 1; k < 6; ++k) {
    // the k-th leg's first swing after the reference's first swing
    int lag = -1;
    for (int s : starts[k]) {
      if (s > starts[0][0]) {
        lag = s - starts[0][0];
        break;
      }
    }
    EXPECT_NEAR(lag, 16 * k, 1) << "leg " << k;  // 16 steps = 0.8 s at 20 hz
  }
}

TEST(Locomotion, TcSwingsForwardDuringSwing) {
  Locomotion nlc(gait_defaults(Gait::kWave));
  for (int t = 0; t < 300; ++t) nlc.step();
  double prev = nlc.legs()[kR3].tc;
  int forward_in_swing = 0, swing_steps = 0;
  for (int t = 0; t < 300; ++t) {
    const auto& legs = nlc.step();
    if (legs[kR3].swing) {
      ++swing_steps;
      forward_in_swing += legs[kR3].tc > prev;
    }
    prev = legs[kR3].tc;
  }
  EXPECT_GT(swing_steps, 0);
  EXPECT_GE(forward_in_swing, swing_steps - 2);
}

TEST(Vrn, ApproximatesAProductAndReversesWithTheSteeringInput) {
  Vrn v;
  EXPECT_NEAR(v.step(1.0, 1.0), 0.86, 0.02);
  EXPECT_NEAR(v.step(1.0, -1.0), -0.86, 0.02);
  EXPECT_NEAR(v.step(-1.0, -1.0), 0.86, 0.02);
  EXPECT_NEAR(v.step(0.7, 0.0), 0.0, 1e-9);
  EXPECT_NEAR(v.step(0.0, 1.0), 0.0, 1e-9);
}

// which legs swing together, over many cycles
TEST(Locomotion, TetrapodSwingsDiagonalPairs) {
  Locomotion nlc(gait_defaults(Gait::kTetrapod));
  int most = 0;
  for (int t = 0; t < 400; ++t) {
    const auto& legs = nlc.step();
    int swinging = 0;
    for (const auto& l : legs) swinging += l.swing;
    most = std::max(most, swinging);
    // a segment's two legs never swing together
    EXPECT_FALSE(legs[kR1].swing && legs[kL1].swing) << t;
    EXPECT_FALSE(legs[kR2].swing && legs[kL2].swing) << t;
    EXPECT_FALSE(legs[kR3].swing && legs[kL3].swing) << t;
    // the pairs are diagonal: R3 with L2, R2 with L1, R1 with L3
    if (legs[kR3].swing) {
      EXPECT_FALSE(legs[kL3].swing || legs[kR2].swing) << t;
    }
  }
  EXPECT_LE(most, 3);  // a pair, with the next one lifting as the last lands
}

TEST(Locomotion, TripodUsesHalfPeriodDelays) {
  const LocomotionConfig c = gait_defaults(Gait::kTripod);
  EXPECT_NEAR(c.cpg.mi, 0.18, 1e-12);
  EXPECT_EQ(c.delay_steps, 15);  // half of the 30.4-step period
}

}  // namespace
}  // namespace amosclimb
