#include "world/mujoco/servo_modes.hpp"

#include <algorithm>
#include <cmath>

#include "amosclimb/world/servo.hpp"

namespace amosclimb {
namespace {

constexpr int kMaxPasses = 8;  // redone substeps at most, after the first
// coupled through the contacts, a motor can cycle between its modes: after this many switches
// it stays a torque source and its torque is solved for the kink where it equals its line
constexpr int kSwitchesBeforeSettling = 2;
constexpr double kSettleTolerance = 1e-4;  // of the motor's bound [-]
constexpr double kBoundSlack = 1e-9;       // relative: a torque this close to its bound is at it

bool settling(const MotorMode& motor) {
  return motor.switches > kSwitchesBeforeSettling;
}

// the torque the motor's line asks for at the joint's speed now [N m]
double on_line(const MotorMode& motor, const mjData* d, int dof) {
  return motor.line * (motor.command - d->qvel[dof]);
}

}  // namespace

ServoModes::ServoModes(const mjModel* m, const MjIndex& index, const RobotModel& model,
                       const ServoConfig& servo)
    : index_(index),
      model_(model),
      servo_(servo),
      motors_(model.joints.size()),
      saved_qpos_(static_cast<size_t>(m->nq)),
      saved_qvel_(static_cast<size_t>(m->nv)),
      saved_warm_(static_cast<size_t>(m->nv)) {
  for (size_t j = 0; j < motors_.size(); ++j) motors_[j].line = m->dof_damping[index.dof[j]];
}

void ServoModes::substep(mjModel* m, mjData* d, const std::vector<double>& targets) {
  plan(m, d, targets);
  save(m, d);
  for (int pass = 0;; ++pass) {
    apply(m, d);
    mj_step(m, d);
    if (pass == kMaxPasses || !switch_contradicted_modes(d)) break;
    restore(m, d);
  }
  if (!settle_below_the_line(d)) return;
  restore(m, d);
  apply(m, d);
  mj_step(m, d);
}

// each motor starts on its line unless the line asks for more than its bound
void ServoModes::plan(const mjModel* m, const mjData* d, const std::vector<double>& targets) {
  for (size_t j = 0; j < motors_.size(); ++j) {
    MotorMode& motor = motors_[j];
    const double angle = d->qpos[index_.qpos[j]], omega = d->qvel[index_.dof[j]];
    const MotorSetting ms =
        servo_motor(targets[j], angle, model_.joints[j], servo_, m->opt.timestep);
    motor.command = ms.velocity;
    motor.bound = motor.limit = ms.max_torque;
    const double drive = motor.line * (ms.velocity - omega);
    motor.mode = std::abs(drive) <= motor.bound ? 0 : (drive > 0 ? 1 : -1);
    motor.switches = 0;
    motor.over = SettleTry{};
    motor.under = SettleTry{};
  }
}

void ServoModes::apply(mjModel* m, mjData* d) const {
  for (size_t j = 0; j < motors_.size(); ++j) {
    const MotorMode& motor = motors_[j];
    const int dof = index_.dof[j];
    m->dof_damping[dof] = motor.mode == 0 ? motor.line : 0.0;
    d->qfrc_applied[dof] = motor.mode == 0 ? motor.line * motor.command : motor.mode * motor.bound;
  }
}

// after a pass, a motor whose outcome contradicts its mode switches: on its line but past
// its bound -> at the bound in that direction; at its bound where the line asks for less ->
// on the line; a motor past kSwitchesBeforeSettling switches settles instead
bool ServoModes::switch_contradicted_modes(const mjData* d) {
  bool changed = false;
  for (size_t j = 0; j < motors_.size(); ++j) {
    MotorMode& motor = motors_[j];
    const double asked = on_line(motor, d, index_.dof[j]);
    if (motor.mode == 0) {
      if (std::abs(asked) <= motor.bound * (1 + kBoundSlack)) continue;
      motor.mode = asked > 0 ? 1 : -1;
    } else if (motor.switches < kSwitchesBeforeSettling) {
      if (asked * motor.mode >= motor.bound * (1 - kBoundSlack)) continue;
      motor.mode = 0;
    } else if (!settle(motor, asked * motor.mode)) {
      continue;
    }
    ++motor.switches;
    changed = true;
  }
  return changed;
}

// a settling motor applied its bound and its line asked `asked` (both along its mode): the
// excess bound - asked rises with the torque, so torques over and under the line bracket
// the kink, and a secant between them finds it (one step if the substep is linear in it);
// at the limit and asked for more is consistent too. false when nothing is to change
bool ServoModes::settle(MotorMode& motor, double asked) const {
  const double tau = motor.bound, excess = tau - asked, tol = kSettleTolerance * motor.limit;
  if (std::abs(excess) <= tol || (excess < 0 && tau >= motor.limit * (1 - kBoundSlack)))
    return false;
  (excess > 0 ? motor.over : motor.under) = SettleTry{tau, excess};
  const SettleTry& hi = motor.over;
  const SettleTry& lo = motor.under;
  if (hi.torque >= 0 && lo.torque >= 0) {
    motor.bound = lo.torque - lo.excess * (hi.torque - lo.torque) / (hi.excess - lo.excess);
  } else {
    motor.bound = std::clamp(asked, 0.0, motor.limit);
  }
  return true;
}

// passes used up with a settling motor still over its line: step once more at the highest
// torque found under it, so no motor ends past its line. true if that step is needed
bool ServoModes::settle_below_the_line(const mjData* d) {
  bool needed = false;
  for (size_t j = 0; j < motors_.size(); ++j) {
    MotorMode& motor = motors_[j];
    if (motor.mode == 0 || !settling(motor) || motor.under.torque < 0) continue;
    const double asked = on_line(motor, d, index_.dof[j]) * motor.mode;
    if (motor.bound - asked <= kSettleTolerance * motor.limit) continue;
    motor.bound = motor.under.torque;
    needed = true;
  }
  return needed;
}

void ServoModes::save(const mjModel* m, const mjData* d) {
  saved_time_ = d->time;
  std::copy(d->qpos, d->qpos + m->nq, saved_qpos_.begin());
  std::copy(d->qvel, d->qvel + m->nv, saved_qvel_.begin());
  std::copy(d->qacc_warmstart, d->qacc_warmstart + m->nv, saved_warm_.begin());
}

void ServoModes::restore(const mjModel*, mjData* d) const {
  d->time = saved_time_;
  std::copy(saved_qpos_.begin(), saved_qpos_.end(), d->qpos);
  std::copy(saved_qvel_.begin(), saved_qvel_.end(), d->qvel);
  std::copy(saved_warm_.begin(), saved_warm_.end(), d->qacc_warmstart);
}

}  // namespace amosclimb
