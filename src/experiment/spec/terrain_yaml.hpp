#pragma once
// world.terrain from a scenario's world map (terrain_yaml.cpp).
#include <vector>

#include "amosclimb/terrain/terrain.hpp"
#include "strict_reader.hpp"

namespace amosclimb {

// the pieces, each checked (ranges, the heightfield's memory bound, overlaps)
std::vector<TerrainPiece> read_terrain(const StrictMap& world);
// refuses a step_obstacle whose footprint overlaps a ground piece (solids in one another)
void check_step_clear(const StrictMap& step_map, const Footprint& step,
                      const std::vector<TerrainPiece>& pieces);

}  // namespace amosclimb
