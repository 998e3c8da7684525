#include "amosclimb/control/leg_reflexes.hpp"

#include <algorithm>
#include <cmath>

namespace amosclimb {

LegShift LegReflexes::step(const LegReflexInputs& in) {
  // forward model: the CTr efference copy runs through a chain of neurons (one step each);
  // the expected-contact neuron follows the strongest lift in the chain, so lift-off is
  // expected at once and touch-down only after the chain's latency (servo and fall)
  efference_.push_back(in.ctr_command);
  while (static_cast<int>(efference_.size()) > search_.forward_delay + 1) efference_.pop_front();
  const double lift = *std::max_element(efference_.begin(), efference_.end());
  forward_ = std::tanh(0.5 * forward_ + 3.0 * lift);
  delta_ = in.fc - forward_;
  if (in.swing_started) delta_star_ = 0.0;
  if (search_.enabled && delta_ >= search_.error_threshold) delta_star_ += std::abs(delta_);
  // ir preprocessing: a recurrent low-pass and a noise floor (paper iv.a: filtering noise)
  ir_lowpassed_ = elevator_.ir_lowpass * ir_lowpassed_ + (1 - elevator_.ir_lowpass) * in.ir;
  ir_pre_ = std::max(0.0, ir_lowpassed_ - elevator_.ir_floor) / (1 - elevator_.ir_floor);
  // elevator: ir threshold neuron, swing only, held through the swing by its self-connection
  const double ir_drive = std::max(0.0, elevator_.gain * (ir_pre_ - elevator_.threshold));
  const double e_in = elevator_.enabled && in.swing ? std::min(1.0, ir_drive) : 0.0;
  sigma_e_ = in.swing ? std::min(1.0, std::max(e_in, elevator_.hold * sigma_e_)) : 0.0;

  LegShift shift;
  if (search_.enabled) {
    const double scale = front_ ? search_.front_scale : 1.0;
    const double s = std::min(search_.max_shift, scale * search_.gain * delta_star_);
    shift.ctr -= s;
    shift.fti += s * search_.fti_ratio;
  }
  shift.ctr += sigma_e_ * elevator_.ctr_shift;
  shift.fti += sigma_e_ * elevator_.fti_shift;
  return shift;
}

}  // namespace amosclimb
