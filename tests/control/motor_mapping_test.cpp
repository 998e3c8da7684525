#include "amosclimb/control/motor_mapping.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "amosclimb/model/urdf_loader.hpp"
#include "test_paths.hpp"

namespace amosclimb {
namespace {

constexpr double kDeg = M_PI / 180.0;

PreMotor uniform(double signal) {
  PreMotor p;
  p.tc.fill(signal);
  p.ctr.fill(signal);
  p.fti.fill(signal);
  p.bj = signal;
  return p;
}

// the public code's tc ranges (robot angle, degrees; + = the leg swings forward)
TEST(MotorMapping, DefaultTcRangesAreThePublicCodes) {
  const MotorMappingConfig c;
  const MotorCommand lo = map_motors(uniform(-1.0), c), hi = map_motors(uniform(1.0), c);
  for (int leg : {kR1, kL1}) {
    EXPECT_NEAR(lo.target[joint_id(leg, kTC)], 0.0 * kDeg, 1e-12);
    EXPECT_NEAR(hi.target[joint_id(leg, kTC)], 50.0 * kDeg, 1e-12);
  }
  for (int leg : {kR2, kL2}) {
    EXPECT_NEAR(lo.target[joint_id(leg, kTC)], -30.0 * kDeg, 1e-12);
    EXPECT_NEAR(hi.target[joint_id(leg, kTC)], 20.0 * kDeg, 1e-12);
  }
  for (int leg : {kR3, kL3}) {
    EXPECT_NEAR(lo.target[joint_id(leg, kTC)], -60.0 * kDeg, 1e-12);
    EXPECT_NEAR(hi.target[joint_id(leg, kTC)], -10.0 * kDeg, 1e-12);
  }
}

// stance (-1) and swing (+1) of the femur and tibia, and the backbone's +-30 deg
TEST(MotorMapping, DefaultCtrFtiAndBackboneRanges) {
  const MotorMappingConfig c;
  const MotorCommand stance = map_motors(uniform(-1.0), c), swing = map_motors(uniform(1.0), c);
  for (int leg = 0; leg < kLegs; ++leg) {
    EXPECT_NEAR(stance.target[joint_id(leg, kCTr)], 30.0 * kDeg, 1e-12);
    EXPECT_NEAR(swing.target[joint_id(leg, kCTr)], 60.0 * kDeg, 1e-12);
    EXPECT_NEAR(stance.target[joint_id(leg, kFTi)], -115.0 * kDeg, 1e-12);
    EXPECT_NEAR(swing.target[joint_id(leg, kFTi)], -105.0 * kDeg, 1e-12);
  }
  EXPECT_NEAR(stance.target[kBackbone], -30.0 * kDeg, 1e-12);
  EXPECT_NEAR(swing.target[kBackbone], 30.0 * kDeg, 1e-12);
}

// angle = mid + half * signal in degrees, each joint kind from its own row of the config
TEST(MotorMapping, EachJointKindUsesItsOwnMidAndHalf) {
  MotorMappingConfig c;
  c.tc_front = {10.0, 2.0};
  c.tc_middle = {20.0, 3.0};
  c.tc_hind = {30.0, 4.0};
  c.ctr = {40.0, 5.0};
  c.fti = {-50.0, 6.0};
  c.bj = {7.0, 8.0};
  PreMotor p;
  for (int leg = 0; leg < kLegs; ++leg) {
    p.tc[leg] = 0.1 * (leg + 1);
    p.ctr[leg] = -0.2 * (leg + 1);
    p.fti[leg] = 0.05 * leg;
  }
  p.bj = -0.5;
  const MotorCommand cmd = map_motors(p, c);
  const JointMap tc_of[3] = {c.tc_front, c.tc_middle, c.tc_hind};
  for (int leg = 0; leg < kLegs; ++leg) {
    const JointMap& tc = tc_of[leg % 3];
    EXPECT_NEAR(cmd.target[joint_id(leg, kTC)], (tc.mid + tc.half * p.tc[leg]) * kDeg, 1e-12);
    EXPECT_NEAR(cmd.target[joint_id(leg, kCTr)], (40.0 + 5.0 * p.ctr[leg]) * kDeg, 1e-12);
    EXPECT_NEAR(cmd.target[joint_id(leg, kFTi)], (-50.0 + 6.0 * p.fti[leg]) * kDeg, 1e-12);
  }
  EXPECT_NEAR(cmd.target[kBackbone], (7.0 - 8.0 * 0.5) * kDeg, 1e-12);
}

// the mapping is linear: a reflex's shift beyond -1 .. 1 reaches the servo as it is
TEST(MotorMapping, SignalsBeyondUnitRangeAreNotClipped) {
  const MotorMappingConfig c;
  const MotorCommand cmd = map_motors(uniform(-2.0), c);
  EXPECT_NEAR(cmd.target[joint_id(kR1, kCTr)], 15.0 * kDeg, 1e-12);
  EXPECT_NEAR(cmd.target[joint_id(kR1, kFTi)], -120.0 * kDeg, 1e-12);
}

// every signal in -1 .. 1 maps inside the joint's limits of the shipped model
TEST(MotorMapping, DefaultRangesLieWithinTheModelsJointLimits) {
  const RobotModel model = load_urdf(test::amos2_urdf());
  const MotorMappingConfig c;
  for (double signal : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
    const MotorCommand cmd = map_motors(uniform(signal), c);
    for (int id = 0; id < kJoints; ++id) {
      const int j = model.joint_index(joint_name(id));
      ASSERT_GE(j, 0) << joint_name(id);
      EXPECT_GT(cmd.target[id], model.joints[j].lower) << joint_name(id) << " at " << signal;
      EXPECT_LT(cmd.target[id], model.joints[j].upper) << joint_name(id) << " at " << signal;
    }
  }
}

}  // namespace
}  // namespace amosclimb
