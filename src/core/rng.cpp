#include "amosclimb/core/rng.hpp"

#include <cmath>

namespace amosclimb {

std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b) {
  std::uint64_t z = a + 0x9E3779B97F4A7C15ULL * (b + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t trial_seed(std::uint64_t experiment_seed, double height_m, int trial_index) {
  const auto height_um = static_cast<std::uint64_t>(std::llround(height_m * 1e6));
  return mix_seed(mix_seed(experiment_seed, height_um), static_cast<std::uint64_t>(trial_index));
}

}  // namespace amosclimb
