#include "rays.hpp"

#include <algorithm>

namespace amosclimb {

Pose sensor_pose(const World& world, const Sensor& sensor) {
  return world.link_pose(sensor.link) * sensor.origin;
}

namespace {
double grid_angle(int i, int n, double lo, double hi) {
  return n <= 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * i / (n - 1);
}
}  // namespace

std::vector<Vec3> ray_directions(const Pose& frame, const Sensor& sensor) {
  std::vector<Vec3> dirs;
  dirs.reserve(static_cast<size_t>(sensor.horizontal_samples * sensor.vertical_samples));
  for (int v = 0; v < sensor.vertical_samples; ++v) {
    const double pitch =
        grid_angle(v, sensor.vertical_samples, sensor.vertical_min, sensor.vertical_max);
    for (int h = 0; h < sensor.horizontal_samples; ++h) {
      const double yaw =
          grid_angle(h, sensor.horizontal_samples, sensor.horizontal_min, sensor.horizontal_max);
      // positive vertical angle looks up
      const Vec3 local(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                       std::sin(pitch));
      dirs.push_back(frame.rotation * local);
    }
  }
  return dirs;
}

double ray_distance(const World& world, const Vec3& origin, const Vec3& dir, double range) {
  constexpr double kBack = 0.01;  // [m] start inside the robot's own shape
  const double d = world.cast_ray(origin - kBack * dir, dir, range + kBack);
  if (d < 0) return -1.0;
  return std::max(0.0, d - kBack);
}

}  // namespace amosclimb
