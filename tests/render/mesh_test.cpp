#include "render/mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace amosclimb::render {
namespace {

void expect_well_formed(const Mesh& m) {
  ASSERT_EQ(m.indices.size() % 3, 0u);
  for (std::uint32_t i : m.indices) ASSERT_LT(i, m.vertices.size());
  for (const Vertex& v : m.vertices) {
    EXPECT_NEAR(std::hypot(v.normal[0], v.normal[1], v.normal[2]), 1.0, 1e-6);
  }
}

TEST(Mesh, BoxHasSixFlatFaces) {
  const Mesh m = unit_box();
  expect_well_formed(m);
  EXPECT_EQ(m.vertices.size(), 24u);
  EXPECT_EQ(m.index_count(), 36);
  for (const Vertex& v : m.vertices) {
    EXPECT_EQ(std::abs(v.position[0]) + std::abs(v.position[1]) + std::abs(v.position[2]), 1.5f);
    EXPECT_EQ(v.stretch, 0.0f);
  }
}

// the caps' vertices carry +-0.5 so the shader can move them apart; unit radius throughout
TEST(Mesh, CapsuleIsTwoStretchableHemispheres) {
  const Mesh m = unit_capsule(8, 2);
  expect_well_formed(m);
  EXPECT_EQ(m.vertices.size(), 2u * (8 * 2 + 1));
  // two caps of 8 (stacks - 1) quads and a fan each, the wall's 8 quads
  EXPECT_EQ(m.index_count(), 3 * (2 * (8 * 2 + 8) + 2 * 8));
  for (const Vertex& v : m.vertices) {
    EXPECT_NEAR(std::hypot(v.position[0], v.position[1], v.position[2]), 1.0, 1e-6);
    EXPECT_EQ(std::abs(v.stretch), 0.5f);
    EXPECT_GE(v.position[2] * v.stretch, 0.0f);  // each vertex moves with its own cap
  }
}

// z = x / 2: every normal leans back against the slope
TEST(Mesh, HeightfieldNormalsFollowTheSlope) {
  HeightfieldView f;
  f.origin = Vec3(1, 2, 3);
  f.cell_m = 0.5;
  f.nx = 4;
  f.ny = 3;
  for (int iy = 0; iy < f.ny; ++iy)
    for (int ix = 0; ix < f.nx; ++ix) f.heights.push_back(0.25 * ix);
  const Mesh m = heightfield_mesh(f);
  expect_well_formed(m);
  EXPECT_EQ(m.vertices.size(), 12u);
  EXPECT_EQ(m.index_count(), 6 * 3 * 2);
  const Vertex& corner = m.vertices[f.nx + 1];
  EXPECT_FLOAT_EQ(corner.position[0], 1.5f);
  EXPECT_FLOAT_EQ(corner.position[1], 2.5f);
  EXPECT_FLOAT_EQ(corner.position[2], 3.25f);
  for (const Vertex& v : m.vertices) {
    EXPECT_NEAR(v.normal[0], -0.5 / std::sqrt(1.25), 1e-6);
    EXPECT_NEAR(v.normal[1], 0.0, 1e-6);
  }
}

}  // namespace
}  // namespace amosclimb::render
