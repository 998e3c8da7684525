#include "amosclimb/model/urdf_loader.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "amosclimb/core/error.hpp"
#include "amosclimb/model/robot_layout.hpp"
#include "test_paths.hpp"

namespace amosclimb {
namespace {

const char* kMinimal = R"(<?xml version="1.0"?>
<robot name="mini">
  <link name="base">
    <inertial><mass value="MASS"/><inertia ixx="IXX" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="arm">
    <inertial><mass value="0.1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="j" type="revolute">
    <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    LIMIT
  </joint>
</robot>
)";

std::string minimal(const std::string& mass, const std::string& ixx, const std::string& limit) {
  std::string s = kMinimal;
  s.replace(s.find("MASS"), 4, mass);
  s.replace(s.find("IXX"), 3, ixx);
  s.replace(s.find("LIMIT"), 5, limit);
  return s;
}

const std::string kLimit = R"(<limit lower="-1" upper="1" effort="2" velocity="3"/>)";

std::string error_of(const std::string& xml) {
  try {
    parse_urdf(xml, "robot.urdf");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfLoader, Amos2HasNineteenRevoluteJoints) {
  const RobotModel m = load_urdf(test::amos2_urdf());
  EXPECT_EQ(m.joints.size(), 19u);
  EXPECT_EQ(m.links.size(), 20u);
}

TEST(UrdfLoader, Amos2MassIsTableOne) {
  const RobotModel m = load_urdf(test::amos2_urdf());
  EXPECT_NEAR(m.total_mass(), 4.2, 0.042);
}

TEST(UrdfLoader, Amos2LegLengthFromKinematics) {
  const RobotModel m = load_urdf(test::amos2_urdf());
  const RobotLayout layout = RobotLayout::find(m);
  for (int leg = 0; leg < kLegs; ++leg)
    EXPECT_NEAR(layout.leg_length(m, leg), 0.175, 0.005) << leg_name(leg);
  EXPECT_NEAR(layout.mean_leg_length(m), 0.175, 0.005);
}

TEST(UrdfLoader, Amos2ServoLimits) {
  const RobotModel m = load_urdf(test::amos2_urdf());
  for (const auto& j : m.joints) {
    EXPECT_NEAR(j.effort, j.name == "BJ" ? 8.7 : 2.9, 1e-9) << j.name;
    EXPECT_GT(j.velocity, 0.0);
    EXPECT_LT(j.lower, j.upper);
  }
}

TEST(UrdfLoader, Amos2DeclaresFourteenSensors) {
  const RobotModel m = load_urdf(test::amos2_urdf());
  int contact = 0, ir = 0, us = 0;
  for (const auto& s : m.sensors) {
    contact += s.type == SensorType::kContact;
    ir += s.type == SensorType::kInfrared;
    us += s.type == SensorType::kUltrasonic;
  }
  EXPECT_EQ(contact, 6);
  EXPECT_EQ(ir, 6);
  EXPECT_EQ(us, 2);
}

TEST(UrdfLoader, CheckUrdfAcceptsAmos2) {
  if (std::system("command -v check_urdf >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "check_urdf not installed";
  const std::string cmd = "check_urdf " + test::amos2_urdf() + " >/dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

TEST(UrdfLoader, MissingFileNamesTheFile) {
  try {
    load_urdf("/nonexistent/robot.urdf");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/robot.urdf: error: cannot open the URDF file");
  }
}

TEST(UrdfLoader, MalformedXmlNamesTheLine) {
  const std::string e = error_of("<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n");
  EXPECT_NE(e.find("robot.urdf:"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed XML"), std::string::npos) << e;
}

TEST(UrdfLoader, NegativeMassNamesLinkAndLine) {
  EXPECT_EQ(error_of(minimal("-1", "0.01", kLimit)),
            "robot.urdf:4: error: link 'base' has a non-positive mass");
}

TEST(UrdfLoader, InertiaNotPositiveDefinite) {
  EXPECT_EQ(error_of(minimal("1", "-0.01", kLimit)),
            "robot.urdf:4: error: link 'base' has an inertia that is not positive definite");
}

TEST(UrdfLoader, JointWithoutEffortLimit) {
  EXPECT_EQ(error_of(minimal("1", "0.01", R"(<limit lower="-1" upper="1" velocity="3"/>)")),
            "robot.urdf:11: error: joint 'j' has no effort limit");
}

TEST(UrdfLoader, ServoWithoutNoLoadSpeedNamesTheLine) {
  EXPECT_EQ(
      error_of(minimal("1", "0.01", R"(<limit lower="-1" upper="1" effort="2" velocity="0"/>)")),
      "robot.urdf:11: error: joint 'j' needs a positive velocity (no-load speed), got 0");
}

TEST(UrdfLoader, ServoWithoutStallTorqueNamesTheLine) {
  EXPECT_EQ(
      error_of(minimal("1", "0.01", R"(<limit lower="-1" upper="1" effort="-2.9" velocity="6"/>)")),
      "robot.urdf:11: error: joint 'j' needs a positive effort (stall torque), got -2.9");
}

TEST(UrdfLoader, MinimalModelLoads) {
  const RobotModel m = parse_urdf(minimal("1", "0.01", kLimit), "robot.urdf");
  EXPECT_EQ(m.joints.size(), 1u);
  EXPECT_NEAR(m.total_mass(), 1.1, 1e-12);
}

}  // namespace
}  // namespace amosclimb
