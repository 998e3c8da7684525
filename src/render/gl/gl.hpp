#pragma once
// the one include of the gl headers (osmesa exports the gl 4.5 entry points), and owners for
// gl object names. only files in this folder include it.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
// clang-format off: glext.h needs gl.h first
#include <GL/gl.h>
#include <GL/glext.h>
// clang-format on

#include <utility>

namespace amosclimb::render::gl {

// one gl object name, deleted with its owner; the owner's context must be current then
template <void (*Delete)(GLsizei, const GLuint*)>
class Name {
 public:
  Name() = default;
  explicit Name(GLuint id) : id_(id) {}
  ~Name() {
    if (id_) Delete(1, &id_);
  }
  Name(Name&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  Name& operator=(Name&& o) noexcept {
    if (this != &o) {
      if (id_) Delete(1, &id_);
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  Name(const Name&) = delete;
  Name& operator=(const Name&) = delete;
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

using Buffer = Name<glDeleteBuffers>;
using VertexArray = Name<glDeleteVertexArrays>;
using Texture = Name<glDeleteTextures>;
using Framebuffer = Name<glDeleteFramebuffers>;
using Renderbuffer = Name<glDeleteRenderbuffers>;

template <void (*Gen)(GLsizei, GLuint*), void (*Delete)(GLsizei, const GLuint*)>
Name<Delete> make_name() {
  GLuint id = 0;
  Gen(1, &id);
  return Name<Delete>(id);
}

inline Buffer make_buffer() {
  return make_name<glGenBuffers, glDeleteBuffers>();
}
inline VertexArray make_vertex_array() {
  return make_name<glGenVertexArrays, glDeleteVertexArrays>();
}
inline Texture make_texture() {
  return make_name<glGenTextures, glDeleteTextures>();
}
inline Framebuffer make_framebuffer() {
  return make_name<glGenFramebuffers, glDeleteFramebuffers>();
}
inline Renderbuffer make_renderbuffer() {
  return make_name<glGenRenderbuffers, glDeleteRenderbuffers>();
}

}  // namespace amosclimb::render::gl
