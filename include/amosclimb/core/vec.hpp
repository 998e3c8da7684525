#pragma once
// small geometric types shared by model, world and sensors (plain Eigen).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace amosclimb {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

// a rigid transform: p_world = rotation * p_local + position
struct Pose {
  Vec3 position = Vec3::Zero();
  Quat rotation = Quat::Identity();

  Vec3 apply(const Vec3& p) const { return rotation * p + position; }
  Pose operator*(const Pose& child) const {
    return Pose{apply(child.position), rotation * child.rotation};
  }
};

Quat quat_from_rpy(double roll, double pitch, double yaw);

}  // namespace amosclimb
