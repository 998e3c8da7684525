// vertex and index buffers behind one vertex array object.
#include "gpu_mesh.hpp"

#include <cstddef>

namespace amosclimb::render::gl {
namespace {

void attribute(GLuint location, GLint size, std::size_t offset) {
  glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offset));
  glEnableVertexAttribArray(location);
}

}  // namespace

GpuMesh::GpuMesh(const Mesh& mesh)
    : array_(make_vertex_array()),
      vertices_(make_buffer()),
      indices_(make_buffer()),
      index_count_(mesh.index_count()) {
  glBindVertexArray(array_.id());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)),
               mesh.vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.id());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  attribute(kPositionAttribute, 3, offsetof(Vertex, position));
  attribute(kNormalAttribute, 3, offsetof(Vertex, normal));
  attribute(kStretchAttribute, 1, offsetof(Vertex, stretch));
  glBindVertexArray(0);
}

void GpuMesh::draw() const {
  glBindVertexArray(array_.id());
  glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
}

}  // namespace amosclimb::render::gl
