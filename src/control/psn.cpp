#include "amosclimb/control/psn.hpp"

namespace amosclimb {

Psn::Psn(double swing_threshold) : net_(7, Transfer::kLinear) {
  // gates: a sharp tanh step at the swing threshold (slope 40: the cpg peaks only 0.03
  // above the wave gait's threshold), silenced by the switch (-80)
  constexpr double k = 40.0, off = 80.0;
  for (int i = 3; i < 7; ++i) net_.set_transfer(i, Transfer::kTanh);
  net_.set_weight(3, 0, k);
  net_.set_bias(3, -k * swing_threshold);
  net_.set_weight(3, 2, -off);
  net_.set_weight(4, 1, k);
  net_.set_bias(4, -k * swing_threshold - off);
  net_.set_weight(4, 2, off);
  // outputs: whichever gate is free; the silenced one sits at -1, offset by the bias
  for (int out : {5, 6}) {
    net_.set_weight(out, 3, 3.0);
    net_.set_weight(out, 4, 3.0);
    net_.set_bias(out, 3.0);
  }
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

PsnOutput Psn::output() const {
  return PsnOutput{net_.output(5), net_.output(6)};
}

}  // namespace amosclimb
