// built when cmake found no mujoco: asking for it is a clear error
#include "../engine.hpp"
#include "amosclimb/core/error.hpp"

namespace amosclimb {

bool mujoco_available() {
  return false;
}

std::unique_ptr<WorldEngine> make_mujoco_world(const EngineSetup&) {
  throw Error("world.engine mujoco: this build has no MuJoCo (install libmujoco-dev, rebuild)");
}

}  // namespace amosclimb
