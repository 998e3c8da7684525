#pragma once
// indexed unit meshes for the shape kinds, built once and placed per shape by the vertex
// shader (no gl here).
#include <cstdint>
#include <vector>

#include "amosclimb/render/renderer.hpp"

namespace amosclimb::render {

struct Vertex {
  float position[3];
  float normal[3];
  float stretch;  // moved by stretch * length along z: the capsule's two caps (+-0.5), else 0
};

struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // three per triangle, counter-clockwise from outside
  int index_count() const { return static_cast<int>(indices.size()); }
};

// the cube [-0.5, 0.5]^3, flat faces
Mesh unit_box();
// radius 1 around the origin: two hemispheres (their rings of the same z) and the cylinder
// wall between them, which has no height until the shader stretches the caps apart; with
// length 0 it is a sphere
Mesh unit_capsule(int slices, int cap_stacks);
// the square [-0.5, 0.5]^2 on z = 0, facing +z
Mesh unit_quad();
// the grid as triangles in world coordinates, normals from the slopes; the view must be
// valid (check_heightfield)
Mesh heightfield_mesh(const HeightfieldView& field);

}  // namespace amosclimb::render
