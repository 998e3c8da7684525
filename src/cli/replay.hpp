#pragma once
// a recorded sweep trial, found again: its scenario, overrides and seed.
#include <cstdint>
#include <string>
#include <vector>

#include "amosclimb/experiment/sweep.hpp"

namespace amosclimb::cli {

struct Replay {
  std::string scenario;
  std::vector<std::string> sets;
  std::uint64_t seed = 0;
  TrialRecord record;
};

// checks that the experiment, scenario and urdf still hash to the recorded configuration
Replay prepare_replay(const std::string& dir, const std::string& trial);

}  // namespace amosclimb::cli
