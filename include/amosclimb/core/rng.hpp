#pragma once
// seeded random numbers: every trial owns its generator, nothing global.
#include <cstdint>
#include <random>
#include <string>

namespace amosclimb {

// mixes 64-bit words into a well-spread seed (splitmix64 finaliser)
std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b);

// a trial's seed from the experiment seed, its cell (a hash of the cell's values) and its index
std::uint64_t trial_seed(std::uint64_t experiment_seed, std::uint64_t cell_key, int trial_index);

// fnv-1a hash of a text (stable across platforms and runs)
std::uint64_t text_hash(const std::string& text);

using Rng = std::mt19937_64;

}  // namespace amosclimb
