#pragma once
// where the RobotModel's links, joints and shapes sit in a compiled mujoco model.
#include <mujoco/mujoco.h>

#include <vector>

#include "amosclimb/model/robot_model.hpp"

namespace amosclimb {

struct MjIndex {
  std::vector<int> body;                   // per link: its body id
  std::vector<int> joint, qpos, dof;       // per joint: id, qpos and dof addresses
  std::vector<int> geom_link, geom_shape;  // per geom: the robot link and shape, -1 for the world
  int ground = -1;                         // the ground plane's geom
};

// the index of a model compiled from write_mjcf
MjIndex index_mjcf(const mjModel* m, const RobotModel& model);

}  // namespace amosclimb
