#pragma once
// shared by the ray sensors: a sensor frame's world pose and its ray directions.
#include <vector>

#include "amosclimb/model/robot_model.hpp"
#include "amosclimb/world/world.hpp"

namespace amosclimb {

Pose sensor_pose(const World& world, const Sensor& sensor);
// unit directions in the world of the sensor's scan grid (rays run along the frame's +x)
std::vector<Vec3> ray_directions(const Pose& frame, const Sensor& sensor);
// distance to the nearest surface, starting the ray behind the origin so that a surface
// touching or slightly penetrating the sensor still reads 0; negative when nothing in range
double ray_distance(const World& world, const Vec3& origin, const Vec3& dir, double range);

}  // namespace amosclimb
