#include <algorithm>

#include "amosclimb/sensors/readings.hpp"

namespace amosclimb {

double add_noise(double value, double amplitude, double lo, double hi, Rng& rng) {
  if (amplitude <= 0.0) return value;
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  return std::clamp(value + u(rng), lo, hi);
}

}  // namespace amosclimb
