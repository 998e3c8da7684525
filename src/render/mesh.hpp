#pragma once
// unit triangle meshes for the shape kinds, built once and scaled per shape (no gl here).
#include <vector>

#include "amosclimb/render/renderer.hpp"

namespace amosclimb::render {

// flat triangle list: three floats per vertex in each array
struct Mesh {
  std::vector<float> vertices;
  std::vector<float> normals;
  std::vector<float> colours;  // empty unless the mesh carries its own colours
  int vertex_count() const { return static_cast<int>(vertices.size() / 3); }
};

// the cube [-0.5, 0.5]^3
Mesh unit_box();
// radius 1 around the origin
Mesh unit_sphere(int slices, int stacks);
// radius 1, open side wall from z = -0.5 to 0.5
Mesh unit_cylinder(int slices);
// checkered square on z = 0 around the origin, tiles of `tile` metres, corners on even tiles
Mesh checker_ground(double half_extent, double tile, const Rgb& light, const Rgb& dark);

}  // namespace amosclimb::render
