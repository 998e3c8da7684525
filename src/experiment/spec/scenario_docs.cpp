// the unit and meaning of the terrain pieces' keys, for `amosclimb config --reference` (every
// other key is a row of the key table, src/config/scenario_keys.cpp)
#include "scenario_yaml.hpp"

namespace amosclimb {

const std::vector<KeyDoc>& key_docs() {
  static const std::vector<KeyDoc> docs{
      {"world.terrain.type", "-", "the piece: step, stairs, gap, ramp, box or rough"},
      {"world.terrain.friction", "-", "mu of the feet on the piece"},
      {"world.terrain.step.height", "m", "step height (at most 1)"},
      {"world.terrain.step.distance", "m", "x of its front face"},
      {"world.terrain.step.width", "m", "extent across the walking direction"},
      {"world.terrain.step.depth", "m", "extent along the walking direction"},
      {"world.terrain.stairs.count", "-", "number of steps (1..50)"},
      {"world.terrain.stairs.rise", "m", "height of each step (at most 0.5)"},
      {"world.terrain.stairs.run", "m", "tread length of each step"},
      {"world.terrain.stairs.distance", "m", "x of the first riser"},
      {"world.terrain.stairs.width", "m", "extent across the walking direction"},
      {"world.terrain.stairs.top", "m", "landing length after the last riser"},
      {"world.terrain.gap.width", "m", "trench length along x (at most 2)"},
      {"world.terrain.gap.depth", "m",
       "trench depth: two platforms this high, the ground plane is the trench floor (at most 1)"},
      {"world.terrain.gap.distance", "m", "x of the trench's near edge"},
      {"world.terrain.gap.before", "m", "near platform length, ending at the edge"},
      {"world.terrain.gap.after", "m", "far platform length"},
      {"world.terrain.gap.lateral", "m", "platform extent across the walking direction"},
      {"world.terrain.ramp.angle_deg", "deg", "slope angle (at most 60)"},
      {"world.terrain.ramp.length", "m", "horizontal length of the rising part"},
      {"world.terrain.ramp.distance", "m", "x where the slope leaves the ground"},
      {"world.terrain.ramp.width", "m", "extent across the walking direction"},
      {"world.terrain.ramp.top", "m", "flat top length; 0: none"},
      {"world.terrain.ramp.down", "-", "a falling side of the same angle after the top"},
      {"world.terrain.box.size", "m", "full extents x, y, z"},
      {"world.terrain.box.position", "m", "centre"},
      {"world.terrain.box.rpy_deg", "deg", "roll, pitch, yaw (urdf convention)"},
      {"world.terrain.rough.amplitude", "m", "highest bump: heights 0..amplitude (at most 0.3)"},
      {"world.terrain.rough.cell", "m", "sample spacing (at least 0.005)"},
      {"world.terrain.rough.wavelength", "m", "bump spacing (at least 2 cells)"},
      {"world.terrain.rough.seed", "-", "the heights' seed: the same seed, the same ground"},
      {"world.terrain.rough.size", "m",
       "extent [x, y], at most 10^6 samples (8 MB); centred on y = 0"},
      {"world.terrain.rough.distance", "m", "x of the near edge"},
  };
  return docs;
}

const KeyDoc* find_key_doc(const std::string& path) {
  for (const auto& d : key_docs()) {
    if (path == d.path) return &d;
  }
  return nullptr;
}

}  // namespace amosclimb
