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

}  // namespace amosclimb
