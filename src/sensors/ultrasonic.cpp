// ultrasonic sensor: a cone of rays; the nearest echo wins (a real sensor reports the first).
#include "amosclimb/sensors/readings.hpp"
#include "rays.hpp"

namespace amosclimb {

double ultrasonic_reading(const World& world, const Sensor& sensor) {
  const Pose frame = sensor_pose(world, sensor);
  double nearest = -1.0;
  for (const Vec3& dir : ray_directions(frame, sensor)) {
    const double d = ray_distance(world, frame.position, dir, sensor.range_max);
    if (d >= 0 && (nearest < 0 || d < nearest)) nearest = d;
  }
  if (nearest < 0) return 0.0;
  return std::clamp(1.0 - nearest / sensor.range_max, 0.0, 1.0);
}

}  // namespace amosclimb
