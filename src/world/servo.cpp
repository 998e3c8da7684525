#include "amosclimb/world/servo.hpp"

#include <algorithm>
#include <cmath>

namespace amosclimb {

double servo_velocity(double target, double angle, double gain, double max_velocity, double dt) {
  const double error = target - angle;
  double v = std::clamp(gain * error, -max_velocity, max_velocity);
  // never command a move past the target within one step
  const double no_overshoot = std::abs(error) / dt;
  return std::clamp(v, -no_overshoot, no_overshoot);
}

double servo_torque_limit(double error, const ServoConfig& servo, double effort) {
  if (servo.stiffness <= 0) return effort;
  return std::min(effort, servo.holding + servo.stiffness * std::abs(error));
}

double stall_torque(const Joint& joint, const ServoConfig& servo) {
  return joint.effort * servo.effort_scale;
}

MotorSetting servo_motor(double target, double angle, const Joint& joint, const ServoConfig& servo,
                         double dt) {
  const double stall = stall_torque(joint, servo);
  MotorSetting m;
  m.velocity = servo_velocity(target, angle, servo.gain, joint.velocity, dt);
  m.max_torque = servo_torque_limit(target - angle, servo, stall);
  // the soft row: torque = (velocity - omega) / cfm, zero at the commanded speed
  if (servo.model == ServoModel::kTorqueSpeed) m.cfm = joint.velocity / stall;
  return m;
}

double torque_speed_limit(double omega, double stall, double no_load) {
  if (omega <= 0) return stall;
  return stall * std::max(0.0, 1.0 - omega / no_load);
}

}  // namespace amosclimb
