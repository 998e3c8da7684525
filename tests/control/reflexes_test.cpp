#include <gtest/gtest.h>

#include "amosclimb/control/leg_reflexes.hpp"
#include "amosclimb/control/us_preprocessing.hpp"

namespace amosclimb {
namespace {

// the input level at which the preprocessed us switches, sweeping slowly up or down
double switching_level(bool rising) {
  UsPreprocessing us{UsPreprocessingConfig{}};
  if (!rising) {
    for (int i = 0; i < 50; ++i) us.step(1.0, 0.0);
  }
  for (int k = 0; k <= 100; ++k) {
    const double x = rising ? k / 100.0 : 1.0 - k / 100.0;
    for (int i = 0; i < 30; ++i) us.step(x, 0.0);
    if (rising ? us.output() > 0.5 : us.output() < 0.5) return x;
  }
  return -1;
}

TEST(UsPreprocessing, HysteresisHasTwoSwitchingLevels) {
  const double on = switching_level(true), off = switching_level(false);
  EXPECT_NEAR(on, 0.35, 0.03);
  EXPECT_NEAR(off, 0.10, 0.03);
  EXPECT_GT(on - off, 0.2);
}

TEST(UsPreprocessing, NoiseAloneNeverSwitchesOn) {
  UsPreprocessing us{UsPreprocessingConfig{}};
  for (int i = 0; i < 200; ++i) us.step(0.02 * (i % 2), 0.0);
  EXPECT_LT(us.output(), 0.05);
}

TEST(UsPreprocessing, StaysOnWhileTheEchoWeakens) {
  UsPreprocessing us{UsPreprocessingConfig{}};
  for (int i = 0; i < 20; ++i) us.step(0.5, 0.2);
  EXPECT_GT(us.output(), 0.9);
  for (int i = 0; i < 20; ++i) us.step(0.2, 0.0);  // below the on level, above the off level
  EXPECT_GT(us.output(), 0.5);
}

LegReflexInputs stance(double fc) {
  LegReflexInputs in;
  in.ctr_command = -1.0;
  in.fc = fc;
  return in;
}

TEST(SearchingReflex, AccumulatesOnlyErrorsAboveThreshold) {
  LegReflexes r{SearchingConfig{}, ElevatorConfig{}, false};
  for (int i = 0; i < 20; ++i) r.step(stance(-1.0));  // expected contact, contact
  EXPECT_EQ(r.delta_star(), 0.0);
  const double small_error = -1.0 + 0.1;  // Delta about 0.1 < 0.15
  for (int i = 0; i < 20; ++i) r.step(stance(small_error));
  EXPECT_EQ(r.delta_star(), 0.0);
  for (int i = 0; i < 5; ++i) r.step(stance(1.0));  // lost contact: Delta about 2
  EXPECT_NEAR(r.delta_star(), 5 * 2.0, 0.1);
}

TEST(SearchingReflex, ShiftsTheLegDownToSearch) {
  LegReflexes r{SearchingConfig{}, ElevatorConfig{}, false};
  for (int i = 0; i < 10; ++i) r.step(stance(-1.0));
  LegShift s;
  for (int i = 0; i < 10; ++i) s = r.step(stance(1.0));
  EXPECT_LT(s.ctr, -0.5);  // femur down
  EXPECT_GT(s.fti, 0.5);   // tibia kept near vertical
}

TEST(SearchingReflex, ResetsAtTheNextSwing) {
  LegReflexes r{SearchingConfig{}, ElevatorConfig{}, false};
  for (int i = 0; i < 10; ++i) r.step(stance(1.0));
  LegReflexInputs swing;
  swing.ctr_command = 1.0;
  swing.swing = swing.swing_started = true;
  r.step(swing);
  EXPECT_EQ(r.delta_star(), 0.0);
}

TEST(ElevatorReflex, LiftsOnlyInSwing) {
  LegReflexes r{SearchingConfig{}, ElevatorConfig{}, false};
  LegReflexInputs in = stance(-1.0);
  in.ir = 0.8;
  LegShift s;
  for (int i = 0; i < 5; ++i) s = r.step(in);
  EXPECT_EQ(r.sigma_e(), 0.0);
  EXPECT_EQ(s.ctr, 0.0);
  in.swing = true;
  in.ctr_command = 1.0;
  in.fc = 1.0;
  for (int i = 0; i < 3; ++i) s = r.step(in);
  EXPECT_NEAR(r.sigma_e(), 1.0, 1e-9);
  EXPECT_GT(s.ctr, 1.0);
  EXPECT_GT(s.fti, 1.0);
}

TEST(ElevatorReflex, IgnoresSensorNoise) {
  LegReflexes r{SearchingConfig{}, ElevatorConfig{}, false};
  LegReflexInputs in;
  in.swing = true;
  in.ctr_command = 1.0;
  for (int i = 0; i < 30; ++i) {
    in.ir = 0.02 * (i % 2);
    r.step(in);
  }
  EXPECT_EQ(r.sigma_e(), 0.0);
}

}  // namespace
}  // namespace amosclimb
