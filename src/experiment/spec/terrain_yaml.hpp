#pragma once
// world.terrain from a scenario's world map (terrain_yaml.cpp).
#include <vector>

#include "amosclimb/terrain/terrain.hpp"
#include "strict_reader.hpp"

namespace amosclimb {

// the pieces, each checked (ranges, the heightfield's memory bound, overlaps)
std::vector<TerrainPiece> read_terrain(const StrictMap& world);

}  // namespace amosclimb
