#pragma once
// the engine registry: each engine's name, factory, solver seeding and its own scenario keys
// (world.NAME.*). an engine is a folder under src/world/ with one entry function listed in
// engines.cpp.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "config/key_table.hpp"
#include "engine.hpp"

namespace amosclimb {

struct EngineEntry {
  Engine id;
  const char* name;  // world.engine's value, and the folder of its keys: world.NAME.*
  bool (*available)();
  std::unique_ptr<WorldEngine> (*make)(const EngineSetup& setup);
  void (*seed)(std::uint64_t seed);  // a trial's solver seed, before its world is built
  std::vector<KeyRow<WorldConfig>> (*keys)();
};

EngineEntry ode_engine();     // src/world/ode/
EngineEntry mujoco_engine();  // src/world/mujoco/

const std::vector<EngineEntry>& engine_registry();
const EngineEntry& engine_entry(Engine id);
// world.engine's choices
std::vector<std::pair<std::string, Engine>> engine_names();

}  // namespace amosclimb
