#pragma once
// the only door to urdfdom: a urdf file in, a checked RobotModel out (or amosclimb::Error).
#include <string>

#include "amosclimb/model/robot_model.hpp"

namespace amosclimb {

RobotModel load_urdf(const std::string& path);
RobotModel parse_urdf(const std::string& xml, const std::string& source_name);

}  // namespace amosclimb
