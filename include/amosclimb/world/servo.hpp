#pragma once
// the position servo law, kept free of ode so it can be tested alone.
#include "amosclimb/model/robot_model.hpp"
#include "amosclimb/world/config.hpp"

namespace amosclimb {

// motor velocity [rad/s] that drives angle to target: proportional, within +-max_velocity,
// and never past the target within one step of length dt
double servo_velocity(double target, double angle, double gain, double max_velocity, double dt);

// torque available to the servo [N m]: grows with the position error at `stiffness` (a
// hobby servo's proportional loop), from `holding` up to the joint's effort limit
double servo_torque_limit(double error, const ServoConfig& servo, double effort);

// a joint's stall torque [N m]: the urdf effort times the scenario's effort scale
double stall_torque(const Joint& joint, const ServoConfig& servo);

// one step's settings of a joint's velocity motor (ode's dParamVel, dParamFMax, dParamCFM)
struct MotorSetting {
  double velocity = 0.0;    // commanded joint speed [rad/s]
  double max_torque = 0.0;  // bound on the motor torque either way [N m]
  double cfm = 0.0;  // torque_speed: joint speed lost per newton metre [rad/s / N m]; ideal: 0
};

// the motor settings that make the joint follow the servo law of `servo.model`: for
// torque_speed the motor row is soft with cfm = no_load / stall, so its torque is
// stall / no_load * (velocity - omega) at the end of the step, the motor's torque-speed line
MotorSetting servo_motor(double target, double angle, const Joint& joint, const ServoConfig& servo,
                         double dt);

// the torque-speed line [N m]: the largest torque that drives the joint at speed omega in
// the torque's direction; braking (omega against the torque) is bounded by the stall torque
double torque_speed_limit(double omega, double stall, double no_load);

}  // namespace amosclimb
