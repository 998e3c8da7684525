#include "world/engines.hpp"

#include "amosclimb/core/error.hpp"

namespace amosclimb {

const std::vector<EngineEntry>& engine_registry() {
  static const std::vector<EngineEntry> engines{ode_engine(), mujoco_engine()};
  return engines;
}

const EngineEntry& engine_entry(Engine id) {
  for (const auto& e : engine_registry()) {
    if (e.id == id) return e;
  }
  throw Error("unknown engine");
}

std::vector<std::pair<std::string, Engine>> engine_names() {
  std::vector<std::pair<std::string, Engine>> names;
  for (const auto& e : engine_registry()) names.emplace_back(e.name, e.id);
  return names;
}

const char* to_string(Engine e) {
  return engine_entry(e).name;
}

bool engine_available(Engine engine) {
  return engine_entry(engine).available();
}

}  // namespace amosclimb
