#pragma once
// a mesh in gl buffers: uploaded once, then one draw call each time it is drawn.
#include "gl.hpp"
#include "render/mesh.hpp"

namespace amosclimb::render::gl {

// attribute locations the programs use
constexpr GLuint kPositionAttribute = 0;
constexpr GLuint kNormalAttribute = 1;
constexpr GLuint kStretchAttribute = 2;

class GpuMesh {
 public:
  explicit GpuMesh(const Mesh& mesh);
  void draw() const;

 private:
  VertexArray array_;
  Buffer vertices_;
  Buffer indices_;
  GLsizei index_count_ = 0;
};

}  // namespace amosclimb::render::gl
