// coulomb friction of the feet: a sled on three rubber feet slides down a slope steeper than
// atan(mu), and the feet's tangential / normal force is mu.
#include <gtest/gtest.h>

#include <cmath>

#include "amosclimb/model/urdf_loader.hpp"
#include "amosclimb/world/world.hpp"

namespace amosclimb {
namespace {

const char* kSled = R"(<?xml version="1.0"?>
<robot name="sled">
  <link name="sled">
    <inertial><mass value="1.0"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.004"/></inertial>
    <collision name="a"><origin xyz="0.1 0 0"/><geometry><sphere radius="0.012"/></geometry></collision>
    <collision name="b"><origin xyz="-0.05 0.087 0"/><geometry><sphere radius="0.012"/></geometry></collision>
    <collision name="c"><origin xyz="-0.05 -0.087 0"/><geometry><sphere radius="0.012"/></geometry></collision>
  </link>
</robot>
)";

// gravity tilted by `slope` about y: the ground plane is then a slope of that angle
struct SledRun {
  double ratio = 0.0;  // feet tangential / normal, averaged over the last second
  double speed = 0.0;  // [m/s] along the ground after 2 s
};

SledRun slide(double slope, double mu) {
  const RobotModel m = parse_urdf(kSled, "sled.urdf");
  WorldConfig c;
  c.gravity = 9.81 * Vec3(std::sin(slope), 0, -std::cos(slope));
  c.contact.friction = mu;
  World w(m, c, ServoConfig{}, {}, Pose{Vec3(0, 0, 0.0125), Quat::Identity()}, {});
  SledRun r;
  int n = 0;
  for (int i = 0; i < 200; ++i) {
    w.step();
    if (i < 100) continue;
    double normal = 0, tangential = 0;
    for (const char* s : {"a", "b", "c"}) {
      normal += w.shape_normal_force(0, s);
      tangential += w.shape_tangential_force(0, s);
    }
    if (normal > 1.0) {
      r.ratio += tangential / normal;
      ++n;
    }
  }
  r.ratio = n ? r.ratio / n : 0.0;
  r.speed = w.link_velocity(0).x();
  return r;
}

TEST(FootFriction, SledHoldsOnASlopeBelowAtanMu) {
  const SledRun r = slide(std::atan(0.8), 1.0);
  EXPECT_NEAR(r.speed, 0.0, 0.01);
  EXPECT_NEAR(r.ratio, 0.8, 0.05);
}

TEST(FootFriction, SledSlidesOnASlopeAboveAtanMuWithRatioMu) {
  const SledRun r = slide(std::atan(1.5), 1.0);
  RecordProperty("ratio", std::to_string(r.ratio));
  RecordProperty("speed", std::to_string(r.speed));
  EXPECT_GT(r.speed, 1.0);  // a = g (sin - mu cos) = 2.7 m/s^2
  EXPECT_NEAR(r.ratio, 1.0, 0.05);
}

}  // namespace
}  // namespace amosclimb
