#include "amosclimb/control/psn.hpp"

namespace amosclimb {

Psn::Psn(double swing_threshold) : net_(7, Transfer::kLinear) {
  // gates: a sharp tanh step at the swing threshold, silenced by the switch (-20)
  for (int i = 3; i < 7; ++i) net_.set_transfer(i, Transfer::kTanh);
  net_.set_weight(3, 0, 10.0);
  net_.set_bias(3, -10.0 * swing_threshold);
  net_.set_weight(3, 2, -20.0);
  net_.set_weight(4, 1, 10.0);
  net_.set_bias(4, -10.0 * swing_threshold - 20.0);
  net_.set_weight(4, 2, 20.0);
  // outputs: whichever gate is free; the silenced one sits at -1, offset by the bias
  net_.set_weight(5, 3, 2.0);
  net_.set_weight(5, 4, 2.0);
  net_.set_bias(5, 2.0);
  net_.set_weight(6, 3, 2.0);
  net_.set_weight(6, 4, 2.0);
  net_.set_bias(6, 2.0);
  for (int i = 3; i < 7; ++i) net_.set_activity(i, -5.0);
}

PsnOutput Psn::step(double c0, double c1, double phase_switch) {
  // inputs are clamped units: set them, then propagate
  net_.set_activity(0, c0);
  net_.set_activity(1, c1);
  net_.set_activity(2, phase_switch);
  Eigen::VectorXd hold = Eigen::VectorXd::Zero(7);
  hold << c0, c1, phase_switch, 0, 0, 0, 0;
  net_.step(hold);
  return output();
}

PsnOutput Psn::output() const { return PsnOutput{net_.output(5), net_.output(6)}; }

}  // namespace amosclimb
