#pragma once
// seeded random numbers: every trial owns its generator, nothing global.
#include <cstdint>
#include <random>

namespace amosclimb {

// mixes 64-bit words into a well-spread seed (splitmix64 finaliser)
std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b);

// a trial's seed from the experiment seed, its height (mm, rounded) and its index
std::uint64_t trial_seed(std::uint64_t experiment_seed, double height_m, int trial_index);

using Rng = std::mt19937_64;

}  // namespace amosclimb
