#include "amosclimb/control/psn.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace amosclimb {
namespace {

constexpr double kThreshold = 0.85;  // the wave gait's post-processing threshold
const double kSwing = std::tanh(3.0);

// the outputs lag the inputs by one step (gate layer, then output layer): hold them two
PsnOutput settled(Psn& psn, double c0, double c1, double phase_switch) {
  psn.step(c0, c1, phase_switch);
  return psn.step(c0, c1, phase_switch);
}

TEST(Psn, StartsInStance) {
  Psn psn(kThreshold);
  EXPECT_LT(psn.output().ctr, -0.99);
  EXPECT_LT(psn.output().fti, -0.99);
}

TEST(Psn, NormalWalkingSwingsWhileCpgZeroIsAboveTheThreshold) {
  Psn psn(kThreshold);
  const PsnOutput swing = settled(psn, 0.95, -0.5, 0.0);
  EXPECT_NEAR(swing.ctr, kSwing, 1e-3);
  EXPECT_NEAR(swing.fti, kSwing, 1e-3);
  const PsnOutput stance = settled(psn, 0.5, 0.95, 0.0);
  EXPECT_NEAR(stance.ctr, -kSwing, 1e-3);
  EXPECT_NEAR(stance.fti, -kSwing, 1e-3);
}

TEST(Psn, SwitchInputHandsTheSwingToCpgOne) {
  Psn psn(kThreshold);
  // cpg 0 high is ignored once switched
  EXPECT_NEAR(settled(psn, 0.95, -0.5, 1.0).ctr, -kSwing, 1e-3);
  const PsnOutput swing = settled(psn, -0.5, 0.95, 1.0);
  EXPECT_NEAR(swing.ctr, kSwing, 1e-3);
  EXPECT_NEAR(swing.fti, kSwing, 1e-3);
  EXPECT_NEAR(settled(psn, -0.5, 0.5, 1.0).ctr, -kSwing, 1e-3);
  // and switched back, cpg 1 is ignored
  EXPECT_NEAR(settled(psn, -0.5, 0.95, 0.0).ctr, -kSwing, 1e-3);
}

TEST(Psn, SwingStartsOneStepAfterTheCpgCrossesTheThreshold) {
  Psn psn(kThreshold);
  settled(psn, 0.5, 0.0, 0.0);
  EXPECT_LT(psn.step(0.9, 0.0, 0.0).ctr, -0.99);  // gate fired, output not yet
  EXPECT_GT(psn.step(0.9, 0.0, 0.0).ctr, 0.99);
}

TEST(Psn, GatesAreSharpStepsAtTheThreshold) {
  // 0.03 either side of the threshold decides (the wave gait's cpg peaks 0.03 above it)
  Psn psn(kThreshold);
  EXPECT_GT(settled(psn, kThreshold + 0.03, 0.0, 0.0).ctr, 0.9);
  EXPECT_LT(settled(psn, kThreshold - 0.03, 0.0, 0.0).ctr, -0.9);
  // exactly at it the gate is half open: both outputs at tanh(0 * 3 - 3 + 3) = 0
  EXPECT_NEAR(settled(psn, kThreshold, 0.0, 0.0).ctr, 0.0, 1e-6);
}

TEST(Psn, TheSwingThresholdIsTheGaitsPostProcessingThreshold) {
  // the tetrapod gait swings above 0.7, the wave gait above 0.85
  Psn tetrapod(0.7), wave(0.85);
  EXPECT_GT(settled(tetrapod, 0.78, 0.0, 0.0).ctr, 0.99);
  EXPECT_LT(settled(wave, 0.78, 0.0, 0.0).ctr, -0.99);
}

TEST(Psn, InputsPassLinearlyAndTheGatesAndOutputsAreTanh) {
  Psn psn(kThreshold);
  settled(psn, 0.3, -0.2, 0.0);
  const NeuralNet& net = psn.net();
  ASSERT_EQ(net.size(), 7);
  EXPECT_DOUBLE_EQ(net.output(0), 0.3);
  EXPECT_DOUBLE_EQ(net.output(1), -0.2);
  // gate 0: tanh(40 (c0 - threshold)); output: tanh(3 gate0 + 3 gate1 + 3)
  EXPECT_NEAR(net.output(3), std::tanh(40.0 * (0.3 - kThreshold)), 1e-12);
  EXPECT_NEAR(net.output(5), std::tanh(3.0 * net.output(3) + 3.0 * net.output(4) + 3.0), 1e-12);
}

}  // namespace
}  // namespace amosclimb
