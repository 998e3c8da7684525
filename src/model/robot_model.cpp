#include "amosclimb/model/robot_model.hpp"

namespace amosclimb {

int RobotModel::link_index(const std::string& name) const {
  for (size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::joint_index(const std::string& name) const {
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

double RobotModel::total_mass() const {
  double m = 0.0;
  for (const auto& l : links) m += l.mass;
  return m;
}

std::vector<Pose> RobotModel::link_poses(const std::vector<double>& angles) const {
  std::vector<Pose> poses(links.size());
  for (size_t i = 0; i < links.size(); ++i) {
    const int j = links[i].parent_joint;
    if (j < 0) continue;
    const Joint& joint = joints[j];
    const double a = j < static_cast<int>(angles.size()) ? angles[j] : 0.0;
    const Pose rotate{Vec3::Zero(), Quat(Eigen::AngleAxisd(a, joint.axis))};
    poses[i] = poses[joint.parent_link] * joint.origin * rotate;
  }
  return poses;
}

const char* to_string(SensorType type) {
  switch (type) {
    case SensorType::kContact:
      return "contact";
    case SensorType::kInfrared:
      return "infrared";
    case SensorType::kUltrasonic:
      return "ultrasonic";
  }
  return "?";
}

}  // namespace amosclimb
