#pragma once
// the position servo law, kept free of ode so it can be tested alone.

namespace amosclimb {

// motor velocity [rad/s] that drives angle to target: proportional, within +-max_velocity,
// and never past the target within one step of length dt
double servo_velocity(double target, double angle, double gain, double max_velocity, double dt);

}  // namespace amosclimb
