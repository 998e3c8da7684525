#pragma once
// a trial result as json, shared by `run --json` and the trial records.
#include <nlohmann/json.hpp>

#include "amosclimb/experiment/trial.hpp"

namespace amosclimb {

// every field of a result; not-applicable values (no climb, no joint) are null
nlohmann::json result_to_json(const TrialResult& r);
TrialResult result_from_json(const nlohmann::json& j);

}  // namespace amosclimb
