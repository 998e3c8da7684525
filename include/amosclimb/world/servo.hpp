#pragma once
// the position servo law, kept free of ode so it can be tested alone.

#include "amosclimb/world/config.hpp"

namespace amosclimb {

// motor velocity [rad/s] that drives angle to target: proportional, within +-max_velocity,
// and never past the target within one step of length dt
double servo_velocity(double target, double angle, double gain, double max_velocity, double dt);

}  // namespace amosclimb

namespace amosclimb {

// torque available to the servo [N m]: grows with the position error at `stiffness` (a
// hobby servo's proportional loop), from `holding` up to the joint's effort limit
double servo_torque_limit(double error, const ServoConfig& servo, double effort);

}  // namespace amosclimb
