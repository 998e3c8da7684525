#pragma once
// the scenario's key table: every key a scenario file may hold, one row each.
#include <string>
#include <vector>

#include "amosclimb/experiment/scenario.hpp"
#include "config/key_table.hpp"

namespace amosclimb {

using ScenarioKey = KeyRow<Scenario>;

// every row, in reading order; the engines' own rows (world.ode.*, world.mujoco.*) included
const std::vector<ScenarioKey>& scenario_keys();
const ScenarioKey* find_scenario_key(const std::string& path);

// a key renamed: the old name is still read for one release, with a warning
struct RenamedKey {
  std::string old_path;
  std::string new_path;
};
const std::vector<RenamedKey>& renamed_keys();
// the release that drops the old names
constexpr const char* kRenamedKeysRemovedIn = "0.4";

}  // namespace amosclimb
