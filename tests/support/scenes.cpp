#include "scenes.hpp"

#include "amosclimb/model/urdf_loader.hpp"
#include "test_paths.hpp"

namespace amosclimb::test {

const RobotModel& amos2() {
  static const RobotModel model = load_urdf(amos2_urdf());
  return model;
}

std::vector<double> stance_angles(const RobotModel& model) {
  const RobotLayout layout = RobotLayout::find(model);
  const MotorCommand p = stance_posture(MotorMappingConfig{});
  std::vector<double> a(model.joints.size(), 0.0);
  for (int id = 0; id < kJoints; ++id) a[layout.joints[id]] = p.target[id];
  return a;
}

std::unique_ptr<World> standing_world(const std::vector<BoxObstacle>& boxes,
                                      const WorldConfig& config) {
  const RobotModel& m = amos2();
  const auto angles = stance_angles(m);
  // trunk height with the lowest foot just touching
  const auto poses = m.link_poses(angles);
  double lowest = 0.0;
  for (const Foot& f : RobotLayout::find(m).feet)
    lowest = std::min(lowest, poses[f.link].apply(f.centre).z() - f.radius);
  const Pose base{Vec3(0, 0, -lowest + 0.0005), Quat::Identity()};
  return std::make_unique<World>(m, config, ServoConfig{}, boxes, base, angles);
}

void settle(World& world, double seconds) {
  const long n = std::lround(seconds / world.config().dt);
  for (long i = 0; i < n; ++i) world.step();
}

}  // namespace amosclimb::test
