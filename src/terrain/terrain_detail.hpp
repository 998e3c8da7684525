#pragma once
// inside the terrain folder: the heightfield of a rough piece and its height query.
#include "amosclimb/terrain/terrain.hpp"

namespace amosclimb {

// the seeded heights of a rough piece (reproducible from its seed alone)
Heightfield rough_field(const RoughPiece& piece);
// the highest sample of the cell under (x, y), or -inf outside the field [m]
double field_top(const Heightfield& field, double x, double y);

}  // namespace amosclimb
