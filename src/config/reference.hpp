#pragma once
// what the key table tells a reader: the markdown reference and the json schema of a scenario.
#include <string>

#include "amosclimb/experiment/scenario.hpp"

namespace amosclimb {

// one row per key: type, unit, range, default (the given scenario's), meaning
std::string key_reference_markdown(const Scenario& defaults);
// a json schema (draft 2020-12) of scenario files: every key with its type, range and default
std::string scenario_json_schema();

}  // namespace amosclimb
