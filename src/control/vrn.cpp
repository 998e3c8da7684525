#include "amosclimb/control/vrn.hpp"

namespace amosclimb {

Vrn::Vrn() : net_(7, Transfer::kTanh) {
  constexpr double w = 1.7246, b = -2.48285;
  net_.set_transfer(0, Transfer::kLinear);
  net_.set_transfer(1, Transfer::kLinear);
  net_.set_transfer(6, Transfer::kLinear);
  const double sx[4] = {1, -1, 1, -1};
  const double sy[4] = {1, -1, -1, 1};
  for (int h = 0; h < 4; ++h) {
    net_.set_weight(2 + h, 0, w * sx[h]);
    net_.set_weight(2 + h, 1, w * sy[h]);
    net_.set_bias(2 + h, b);
  }
  net_.set_weight(6, 2, 0.5);
  net_.set_weight(6, 3, 0.5);
  net_.set_weight(6, 4, -0.5);
  net_.set_weight(6, 5, -0.5);
}

double Vrn::step(double x, double y) {
  // inputs are clamped; hidden and output follow within the same step so that the
  // product has a fixed two-step latency
  net_.set_activity(0, x);
  net_.set_activity(1, y);
  Eigen::VectorXd in = Eigen::VectorXd::Zero(7);
  in(0) = x;
  in(1) = y;
  net_.step(in);
  net_.step(in);
  return output();
}

}  // namespace amosclimb
