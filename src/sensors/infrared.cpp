// infrared reflex sensor at the front of a leg: one short ray, 1 touching .. 0 at range.
#include "amosclimb/sensors/readings.hpp"
#include "rays.hpp"

namespace amosclimb {

double infrared_reading(const World& world, const Sensor& sensor) {
  const Pose frame = sensor_pose(world, sensor);
  double best = 0.0;
  for (const Vec3& dir : ray_directions(frame, sensor)) {
    const double d = ray_distance(world, frame.position, dir, sensor.range_max);
    if (d >= 0) best = std::max(best, 1.0 - d / sensor.range_max);
  }
  return best;
}

}  // namespace amosclimb
