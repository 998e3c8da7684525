#pragma once
// where gl draws: the osmesa context's own buffer, an enlarged offscreen buffer for
// supersampling, and the light map.
#include <cstdint>
#include <vector>

#include "gl.hpp"

namespace amosclimb::render::gl {

// an osmesa context bound to its own rgba buffer, rows top to bottom
class OsmesaContext {
 public:
  OsmesaContext(int width, int height);  // throws amosclimb::Error
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  void make_current();
  // valid after glFinish
  const std::vector<std::uint8_t>& pixels() const { return buffer_; }

 private:
  OSMesaContext ctx_ = nullptr;
  int width_, height_;
  std::vector<std::uint8_t> buffer_;
};

// colour, depth and stencil at factor times the image size; resolved into the context's
// buffer by a linear blit, which at factor 2 is the mean of each 2x2 block
class SupersampleTarget {
 public:
  SupersampleTarget(int width, int height, int factor);
  void bind() const;
  void resolve() const;  // into the default framebuffer

 private:
  int width_, height_, factor_;
  Framebuffer framebuffer_;
  Renderbuffer colour_, depth_stencil_;
};

// the light map: two depths per texel drawn into `drawn` (min blended, no depth buffer), turned
// into sunlight and blurred on the cpu, sampled from `blurred` (linear, 1 beyond the border:
// fully lit)
class LightMapTarget {
 public:
  explicit LightMapTarget(int size);
  void bind() const;
  // the drawn map, two floats per texel, into a buffer kept for the next read
  const std::vector<float>& read();
  // one float per texel
  void upload(const std::vector<float>& sunlight) const;
  GLuint blurred() const { return blurred_.id(); }
  int size() const { return size_; }

 private:
  int size_;
  Framebuffer framebuffer_;
  Texture drawn_, blurred_;
  std::vector<float> texels_;
};

}  // namespace amosclimb::render::gl
