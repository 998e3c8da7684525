#include "amosclimb/core/vec.hpp"

namespace amosclimb {

Quat quat_from_rpy(double roll, double pitch, double yaw) {
  // urdf convention: fixed-axis roll about x, then pitch about y, then yaw about z
  return Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
              Eigen::AngleAxisd(roll, Vec3::UnitX()));
}

}  // namespace amosclimb
