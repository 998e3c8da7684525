#pragma once
// the servos' soft motor rows as ode's lcp solves them, in mujoco: each motor is either on its
// torque-speed line (its damping, which mujoco's euler step makes implicit, and b v applied)
// or at its torque bound (a torque source); a substep whose outcome contradicts a motor's
// mode is redone with that motor switched.
#include <mujoco/mujoco.h>

#include <vector>

#include "amosclimb/model/robot_model.hpp"
#include "amosclimb/world/config.hpp"
#include "world/mujoco/mj_index.hpp"

namespace amosclimb {

// a torque tried on a settling motor and by how much it exceeded its line [N m]
struct SettleTry {
  double torque = -1.0;  // below 0: none tried
  double excess = 0.0;
};

// one motor within a substep
struct MotorMode {
  double line = 0.0;      // stall / no-load [N m s/rad]
  double command = 0.0;   // this substep's velocity [rad/s]
  double bound = 0.0;     // this substep's torque bound [N m]
  double limit = 0.0;     // the torque bound before settling [N m]
  int mode = 0;           // 0 on the line, +-1 at the bound
  int switches = 0;       // mode changes in this substep
  SettleTry over, under;  // a settling motor's torques found over and under its line
};

class ServoModes {
 public:
  // reads each motor's line from the compiled model's damping (the mjcf wrote stall / no-load)
  ServoModes(const mjModel* m, const MjIndex& index, const RobotModel& model,
             const ServoConfig& servo);
  // one mujoco substep with every servo driving towards its target (model order) [rad]
  void substep(mjModel* m, mjData* d, const std::vector<double>& targets);

 private:
  void plan(const mjModel* m, const mjData* d, const std::vector<double>& targets);
  void apply(mjModel* m, mjData* d) const;
  bool switch_contradicted_modes(const mjData* d);
  bool settle(MotorMode& motor, double asked) const;
  bool settle_below_the_line(const mjData* d);
  void save(const mjModel* m, const mjData* d);
  void restore(const mjModel* m, mjData* d) const;

  const MjIndex& index_;
  const RobotModel& model_;
  ServoConfig servo_;
  std::vector<MotorMode> motors_;  // model joint order
  std::vector<double> saved_qpos_, saved_qvel_, saved_warm_;
  double saved_time_ = 0.0;
};

}  // namespace amosclimb
