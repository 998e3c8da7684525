// framebuffers: osmesa's, the supersampled one, the light map.
#include "targets.hpp"

#include <string>

#include "amosclimb/core/error.hpp"

namespace amosclimb::render::gl {
namespace {

std::string size_text(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

void check_complete(const char* what, int w, int h) {
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw Error(std::string("render: error: cannot make the ") + what + " buffer of " +
                size_text(w, h) + " px");
}

Renderbuffer storage(GLenum format, int w, int h) {
  Renderbuffer rb = make_renderbuffer();
  glBindRenderbuffer(GL_RENDERBUFFER, rb.id());
  glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
  return rb;
}

void float_texture(GLuint id, GLint format, int size, GLint filter) {
  glBindTexture(GL_TEXTURE_2D, id);
  glTexImage2D(GL_TEXTURE_2D, 0, format, size, size, 0, format == GL_RG32F ? GL_RG : GL_RED,
               GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const GLfloat lit[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, lit);
}

}  // namespace

OsmesaContext::OsmesaContext(int width, int height)
    : width_(width), height_(height), buffer_(static_cast<size_t>(width) * height * 4) {
  ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx_) throw Error("render: error: cannot create an osmesa context");
  make_current();
  OSMesaPixelStore(OSMESA_Y_UP, 0);
}

OsmesaContext::~OsmesaContext() {
  OSMesaDestroyContext(ctx_);
}

void OsmesaContext::make_current() {
  if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw Error("render: error: cannot bind the osmesa buffer " + size_text(width_, height_));
  }
}

SupersampleTarget::SupersampleTarget(int width, int height, int factor)
    : width_(width),
      height_(height),
      factor_(factor),
      framebuffer_(make_framebuffer()),
      colour_(storage(GL_RGBA8, width * factor, height * factor)),
      depth_stencil_(storage(GL_DEPTH24_STENCIL8, width * factor, height * factor)) {
  bind();
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            depth_stencil_.id());
  check_complete("supersampled", width * factor, height * factor);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void SupersampleTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
}

void SupersampleTarget::resolve() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, width_ * factor_, height_ * factor_, 0, 0, width_, height_,
                    GL_COLOR_BUFFER_BIT, GL_LINEAR);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

LightMapTarget::LightMapTarget(int size)
    : size_(size),
      framebuffer_(make_framebuffer()),
      drawn_(make_texture()),
      blurred_(make_texture()),
      texels_(2 * static_cast<size_t>(size) * size) {
  float_texture(drawn_.id(), GL_RG32F, size, GL_NEAREST);
  float_texture(blurred_.id(), GL_R32F, size, GL_LINEAR);
  bind();
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, drawn_.id(), 0);
  check_complete("light map", size, size);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void LightMapTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
}

const std::vector<float>& LightMapTarget::read() {
  bind();
  glReadPixels(0, 0, size_, size_, GL_RG, GL_FLOAT, texels_.data());
  return texels_;
}

void LightMapTarget::upload(const std::vector<float>& sunlight) const {
  glBindTexture(GL_TEXTURE_2D, blurred_.id());
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, size_, size_, GL_RED, GL_FLOAT, sunlight.data());
}

}  // namespace amosclimb::render::gl
