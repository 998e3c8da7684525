#pragma once
// the adaptive height search of `amosclimb limit`, for `bench` (cmd_limit.cpp)
#include <vector>

#include "amosclimb/experiment/limit.hpp"
#include "amosclimb/experiment/sweep.hpp"

namespace amosclimb::cli {

LimitResult run_limit_search(const Experiment& e, const SweepOptions& o,
                             const std::vector<double>& targets);

}  // namespace amosclimb::cli
