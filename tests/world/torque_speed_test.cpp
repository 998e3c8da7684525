// the torque-speed servo: a loaded joint runs at the speed the motor line predicts, and the
// motor never puts out more than stall x no-load / 4.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "amosclimb/model/urdf_loader.hpp"
#include "amosclimb/world/servo.hpp"
#include "amosclimb/world/world.hpp"

namespace amosclimb {
namespace {

constexpr double kStall = 2.9, kNoLoad = 6.16;  // the urdf's effort and velocity
constexpr double kLever = 0.1;                  // com of the arm from the axis [m]

// an arm of the given mass on a hinge about `axis` atop a heavy base resting on the ground,
// its com 0.1 m out along x
std::string arm_urdf(double mass, const char* axis) {
  const double iyy = mass * 0.002;  // a short rod about its com
  return std::string(R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base">
    <inertial><mass value="50"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><geometry><box size="0.4 0.4 0.2"/></geometry></collision>
  </link>
  <link name="arm">
    <inertial><origin xyz="0.1 0 0"/><mass value=")") +
         std::to_string(mass) + R"("/>
      <inertia ixx="1e-4" ixy="0" ixz="0" iyy=")" +
         std::to_string(iyy) + R"(" iyz="0" izz=")" + std::to_string(iyy) + R"("/></inertial>
  </link>
  <joint name="j" type="revolute">
    <parent link="base"/><child link="arm"/><origin xyz="0 0 0.5"/><axis xyz=")" +
         axis + R"("/>
    <limit lower="-1.5" upper="1.5" effort="2.9" velocity="6.16"/>
  </joint>
</robot>
)";
}

struct LiftRun {
  double speed_at_level = 0.0;  // mean joint speed while the arm passes horizontal [rad/s]
  double max_power = 0.0;       // largest |torque x speed| [W]
  double max_torque = 0.0;      // largest |torque| [N m]
};

// drives the arm from -1.2 rad towards +1.4 rad (a large error: the servo at full drive)
LiftRun lift(double mass, const char* axis, ServoModel model) {
  const RobotModel m = parse_urdf(arm_urdf(mass, axis), "arm.urdf");
  WorldConfig c;
  c.dt = 0.005;
  ServoConfig s;
  s.model = model;
  World w(m, c, s, {}, Pose{Vec3(0, 0, 0.1), Quat::Identity()}, {-1.2});
  w.set_targets({1.4});
  LiftRun r;
  double sum = 0.0;
  int n = 0;
  for (int i = 0; i < 400 && w.joint_angle(0) < 1.3; ++i) {
    w.step();
    const double a = w.joint_angle(0), omega = w.joint_rate(0), t = w.joint_torque(0);
    r.max_power = std::max(r.max_power, std::abs(t * omega));
    r.max_torque = std::max(r.max_torque, std::abs(t));
    if (std::abs(a) < 0.05) {
      sum += omega;
      ++n;
    }
  }
  r.speed_at_level = n ? sum / n : 0.0;
  return r;
}

TEST(TorqueSpeedLine, BoundFallsFromStallToZeroAtNoLoadSpeed) {
  EXPECT_DOUBLE_EQ(torque_speed_limit(0.0, kStall, kNoLoad), kStall);
  EXPECT_NEAR(torque_speed_limit(0.5 * kNoLoad, kStall, kNoLoad), 0.5 * kStall, 1e-12);
  EXPECT_DOUBLE_EQ(torque_speed_limit(kNoLoad, kStall, kNoLoad), 0.0);
  EXPECT_DOUBLE_EQ(torque_speed_limit(2 * kNoLoad, kStall, kNoLoad), 0.0);
  EXPECT_DOUBLE_EQ(torque_speed_limit(-3.0, kStall, kNoLoad), kStall);  // braking
}

TEST(TorqueSpeedLine, MotorRowIsSoftOnlyForTheTorqueSpeedModel) {
  Joint j;
  j.effort = kStall;
  j.velocity = kNoLoad;
  ServoConfig s;
  EXPECT_NEAR(servo_motor(1.0, 0.0, j, s, 0.01).cfm, kNoLoad / kStall, 1e-12);
  EXPECT_NEAR(servo_motor(1.0, 0.0, j, s, 0.01).velocity, kNoLoad, 1e-12);
  s.effort_scale = 0.5;
  EXPECT_NEAR(servo_motor(1.0, 0.0, j, s, 0.01).max_torque, 0.5 * kStall, 1e-12);
  s.model = ServoModel::kIdeal;
  EXPECT_EQ(servo_motor(1.0, 0.0, j, s, 0.01).cfm, 0.0);
}

// lifting m g r = load through horizontal: the speed there is no_load * (1 - load / stall)
class LoadedLift : public ::testing::TestWithParam<double> {};

TEST_P(LoadedLift, SettlesAtTheSpeedTheLinePredicts) {
  const double load = GetParam() * kStall;
  const LiftRun r = lift(load / (9.81 * kLever), "0 -1 0", ServoModel::kTorqueSpeed);
  const double predicted = kNoLoad * (1.0 - load / kStall);
  RecordProperty("speed_at_level", std::to_string(r.speed_at_level));
  RecordProperty("max_power", std::to_string(r.max_power));
  EXPECT_NEAR(r.speed_at_level, predicted, 0.05 * predicted);
  EXPECT_LE(r.max_power, 1.05 * kStall * kNoLoad / 4);
  EXPECT_LE(r.max_torque, kStall * (1 + 1e-9));
}

INSTANTIATE_TEST_SUITE_P(Loads, LoadedLift, ::testing::Values(0.25, 0.5, 0.75));

TEST(TorqueSpeedServo, UnloadedJointRunsAtTheNoLoadSpeed) {
  const LiftRun r = lift(0.5, "0 0 1", ServoModel::kTorqueSpeed);  // vertical axis: no gravity load
  EXPECT_NEAR(r.speed_at_level, kNoLoad, 0.05 * kNoLoad);
}

// the old ideal servo keeps its speed under load: the check above tells the two apart
TEST(TorqueSpeedServo, IdealServoIgnoresTheLine) {
  const double load = 0.5 * kStall;
  const LiftRun r = lift(load / (9.81 * kLever), "0 -1 0", ServoModel::kIdeal);
  EXPECT_GT(r.speed_at_level, 1.5 * kNoLoad * (1.0 - load / kStall));
  EXPECT_GT(r.max_power, 1.5 * kStall * kNoLoad / 4);
}

}  // namespace
}  // namespace amosclimb
