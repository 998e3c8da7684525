// camera, shading and heightfield checks with the wording the tests pin.
#include "checks.hpp"

#include <cmath>
#include <string>

#include "amosclimb/core/error.hpp"

namespace amosclimb::render {
namespace {

[[noreturn]] void fail(const std::string& message) {
  throw Error("render: error: " + message);
}

std::string size_text(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

}  // namespace

void check_camera(const CameraConfig& c, int supersample) {
  if (c.width < 16 || c.height < 16 || c.width > kMaxImageSize || c.height > kMaxImageSize) {
    fail("image size " + size_text(c.width, c.height) + " outside 16..8192 px");
  }
  if (c.width * supersample > kMaxImageSize || c.height * supersample > kMaxImageSize) {
    fail("image size " + size_text(c.width, c.height) + " supersampled " +
         std::to_string(supersample) + " times is over 8192 px");
  }
  if (!(c.fov_deg > 1.0 && c.fov_deg < 170.0)) fail("fov_deg must be in (1, 170)");
  for (double d : {c.distance_m, c.side_distance_m, c.track_distance_m}) {
    if (!(d > 0.0 && std::isfinite(d))) fail("camera distances must be positive");
  }
  if (!(c.near_m > 0.0 && c.far_m > c.near_m)) fail("need 0 < near_m < far_m");
}

void check_shading(const ShadingConfig& s) {
  if (s.supersample != 1 && s.supersample != 2)
    fail("supersample must be 1 or 2, got " + std::to_string(s.supersample));
  if (!(s.shadow_blur_m >= 0.0 && s.shadow_blur_m <= 0.2))
    fail("shadow_blur_m must be in [0, 0.2] m");
  if (s.shadow_map_px < 32 || s.shadow_map_px > 4096)
    fail("shadow_map_px must be in 32..4096, got " + std::to_string(s.shadow_map_px));
}

void check_heightfield(const HeightfieldView& f, size_t index) {
  const std::string name = "heightfield " + std::to_string(index) + ": ";
  if (f.nx < 2 || f.ny < 2 || f.nx > 4096 || f.ny > 4096)
    fail(name + "nx and ny must be in 2..4096, got " + size_text(f.nx, f.ny));
  if (!(f.cell_m > 0.0 && std::isfinite(f.cell_m))) fail(name + "cell_m must be positive");
  const size_t want = static_cast<size_t>(f.nx) * f.ny;
  if (f.heights.size() != want) {
    fail(name + std::to_string(f.heights.size()) +
         " heights for nx * ny = " + std::to_string(want));
  }
  if (!f.origin.allFinite()) fail(name + "origin must be finite");
  for (double h : f.heights) {
    if (!std::isfinite(h)) fail(name + "heights must be finite");
  }
}

}  // namespace amosclimb::render
