#include "amosclimb/world/servo.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "amosclimb/model/urdf_loader.hpp"
#include "amosclimb/world/world.hpp"
#include "scenes.hpp"

namespace amosclimb {
namespace {

TEST(ServoLaw, ClampsToTheSpeedLimitAndNeverOvershoots) {
  EXPECT_NEAR(servo_velocity(1.0, 0.0, 40.0, 6.0, 0.005), 6.0, 1e-12);
  EXPECT_NEAR(servo_velocity(-1.0, 0.0, 40.0, 6.0, 0.005), -6.0, 1e-12);
  EXPECT_NEAR(servo_velocity(0.01, 0.0, 40.0, 6.0, 0.005), 0.4, 1e-12);
  EXPECT_LE(servo_velocity(0.001, 0.0, 4000.0, 6.0, 0.005) * 0.005, 0.001 + 1e-15);
}

TEST(ServoLaw, TorqueGrowsWithErrorUpToTheEffortLimit) {
  ServoConfig s;
  EXPECT_NEAR(servo_torque_limit(0.0, s, 2.9), s.holding, 1e-12);
  EXPECT_NEAR(servo_torque_limit(0.01, s, 2.9), s.holding + 0.01 * s.stiffness, 1e-12);
  EXPECT_NEAR(servo_torque_limit(1.0, s, 2.9), 2.9, 1e-12);
}

// a 30 deg step on the R1 TC joint of the robot floating without gravity
TEST(ServoInWorld, StepReachesNinetyPercentAtTheVelocityLimit) {
  const RobotModel& m = test::amos2();
  WorldConfig c;
  c.gravity = Vec3::Zero();
  const auto angles = test::stance_angles(m);
  World w(m, c, ServoConfig{}, {}, Pose{Vec3(0, 0, 1.0), Quat::Identity()}, angles);
  const int j = m.joint_index("R1_TC");
  auto targets = angles;
  const double start = w.joint_angle(j), step = 30.0 * M_PI / 180.0;
  targets[j] = start + step;
  w.set_targets(targets);
  double t90 = -1;
  for (int i = 0; i < 200 && t90 < 0; ++i) {
    w.step();
    if (w.joint_angle(j) - start >= 0.9 * step) t90 = w.time();
  }
  const double ideal = 0.9 * step / m.joints[j].velocity;  // 0.077 s at 6.16 rad/s
  RecordProperty("t90_s", std::to_string(t90));
  EXPECT_GE(t90, ideal - 0.005);
  EXPECT_LE(t90, ideal + 0.03);
}

const char* kArm = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base">
    <inertial><mass value="50"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><geometry><box size="0.4 0.4 0.2"/></geometry></collision>
  </link>
  <link name="arm">
    <inertial><origin xyz="0.5 0 0"/><mass value="1.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
  </link>
  <joint name="j" type="revolute">
    <parent link="base"/><child link="arm"/><origin xyz="0 0 0.5"/><axis xyz="0 -1 0"/>
    <limit lower="-1.5" upper="1.5" effort="2.9" velocity="6"/>
  </joint>
</robot>
)";

// 1 kg at 0.5 m needs 4.9 N m to hold horizontal: the 2.9 N m servo must give way
TEST(ServoInWorld, OverloadedJointGivesWayWithinItsEffortLimit) {
  const RobotModel m = parse_urdf(kArm, "arm.urdf");
  World w(m, WorldConfig{}, ServoConfig{}, {}, Pose{Vec3(0, 0, 0.1), Quat::Identity()}, {0.0});
  w.set_targets({0.0});
  double max_torque = 0.0;
  for (int i = 0; i < 200; ++i) {
    w.step();
    // until it rests on its stop (a stop's force is not the servo's)
    if (w.joint_angle(0) > m.joints[0].lower + 0.05)
      max_torque = std::max(max_torque, std::abs(w.joint_torque(0)));
  }
  EXPECT_LT(w.joint_angle(0), -0.3);  // sagged down (+ is up)
  EXPECT_LE(max_torque, 2.9 * (1 + 1e-9));
  EXPECT_GT(max_torque, 2.8);  // it did push with all it has
}

TEST(ServoInWorld, FullEffortServoReadsTheStaticTorqueExactly) {
  std::string xml = kArm;
  xml.replace(xml.find("<mass value=\"1.0\"/>"), 19, "<mass value=\"0.2\"/>");
  const RobotModel m = parse_urdf(xml, "arm.urdf");
  ServoConfig stiff;
  stiff.stiffness = 0.0;  // always the full effort: no compliance, no jitter
  World w(m, WorldConfig{}, stiff, {}, Pose{Vec3(0, 0, 0.1), Quat::Identity()}, {0.0});
  w.set_targets({0.0});
  for (int i = 0; i < 600; ++i) w.step();
  // m g r cos(angle) through joint feedback (the torque-speed servo sags a little)
  EXPECT_NEAR(w.joint_torque(0), 0.2 * 9.81 * 0.5 * std::cos(w.joint_angle(0)), 1e-4);
}

// the torque-speed servo holds a load at the error where its line gives the load's torque:
// stall / no_load * gain * error = m g r
TEST(ServoInWorld, TorqueSpeedServoHoldsAtTheErrorItsLinePredicts) {
  std::string xml = kArm;
  xml.replace(xml.find("<mass value=\"1.0\"/>"), 19, "<mass value=\"0.2\"/>");
  const RobotModel m = parse_urdf(xml, "arm.urdf");
  const ServoConfig s;
  World w(m, WorldConfig{}, s, {}, Pose{Vec3(0, 0, 0.1), Quat::Identity()}, {0.0});
  w.set_targets({0.0});
  for (int i = 0; i < 400; ++i) w.step();
  const double load = 0.2 * 9.81 * 0.5;
  const double error = load * m.joints[0].velocity / (m.joints[0].effort * s.gain);
  EXPECT_NEAR(-w.joint_angle(0), error, 0.05 * error);
  EXPECT_NEAR(w.joint_torque(0), load * std::cos(w.joint_angle(0)), 1e-3);
}

TEST(ServoInWorld, LightLoadIsHeldAtTheTarget) {
  std::string xml = kArm;
  xml.replace(xml.find("<mass value=\"1.0\"/>"), 19, "<mass value=\"0.2\"/>");
  const RobotModel m = parse_urdf(xml, "arm.urdf");
  ServoConfig ideal;
  ideal.model = ServoModel::kIdeal;
  World w(m, WorldConfig{}, ideal, {}, Pose{Vec3(0, 0, 0.1), Quat::Identity()}, {0.0});
  w.set_targets({0.0});
  for (int i = 0; i < 400; ++i) w.step();
  // the compliant servo jitters by a fraction of a degree: average over a second
  double angle = 0.0, torque = 0.0;
  for (int i = 0; i < 200; ++i) {
    w.step();
    angle += w.joint_angle(0) / 200;
    torque += w.joint_torque(0) / 200;
    EXPECT_NEAR(w.joint_angle(0), 0.0, 0.03);  // within 2 deg
  }
  EXPECT_NEAR(angle, 0.0, 0.02);
  EXPECT_NEAR(std::abs(torque), 0.2 * 9.81 * 0.5, 0.03);  // it carries the arm's weight
}

TEST(World, BlowUpIsReportedNotHidden) {
  WorldConfig c;
  c.gravity = Vec3(0, 0, -1e200);
  auto w = test::standing_world({}, c);
  StepStatus s = StepStatus::kOk;
  for (int i = 0; i < 10 && s == StepStatus::kOk; ++i) s = w->step();
  EXPECT_EQ(s, StepStatus::kNumericalFailure);
}

TEST(World, SetTargetsChecksItsSize) {
  auto w = test::standing_world();
  try {
    w->set_targets({0.0, 1.0});
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_STREQ(e.what(), "set_targets: 2 targets for 19 joints");
  }
}

}  // namespace
}  // namespace amosclimb
