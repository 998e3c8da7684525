#include "amosclimb/control/us_preprocessing.hpp"

#include <algorithm>
#include <cmath>

namespace amosclimb {

double UsPreprocessing::step(double us_left, double us_right) {
  const double us = std::max(us_left, us_right);
  if (!config_.enabled) return output_ = us;
  const double a = config_.w_input * us + config_.w_self * output_ + config_.bias;
  output_ = 1.0 / (1.0 + std::exp(-a));
  return output_;
}

}  // namespace amosclimb
