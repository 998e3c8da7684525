// light frame fitting, the shadow's screen rectangle and the map blur.
#include "shadow.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace amosclimb::render {
namespace {

constexpr double kFadeM = 0.015;    // a receiver this far behind the robot is 1/e lit [m]
constexpr double kNearGapM = 0.05;  // eye to the robot's bounding sphere [m]

// radius of a sphere around the shape's centre that holds it
double extent(const GeomView& g) {
  switch (g.type) {
    case ShapeType::kBox:
      return 0.5 * g.size.norm();
    case ShapeType::kCapsule:
      return g.radius + 0.5 * g.length;
    case ShapeType::kSphere:
      return g.radius;
  }
  return 0.0;
}

// orthographic projection of the box [-h, h]^2 x [near, far] seen along -z
Eigen::Matrix4d ortho(double h, double near_m, double far_m) {
  Eigen::Matrix4d p = Eigen::Matrix4d::Identity();
  p(0, 0) = 1.0 / h;
  p(1, 1) = 1.0 / h;
  p(2, 2) = -2.0 / (far_m - near_m);
  p(2, 3) = -(far_m + near_m) / (far_m - near_m);
  return p;
}

// where the line through a map corner along the light reaches height z
std::array<Vec3, 4> corners_at(const LightFrame& l, double z) {
  std::array<Vec3, 4> out;
  const Vec3 down = -sun_direction();
  int k = 0;
  for (double a : {-1.0, 1.0}) {
    for (double b : {-1.0, 1.0}) {
      const Vec3 start = l.eye + l.half_size_m * (a * l.right + b * l.up);
      out[k++] = start + down * ((z - start.z()) / down.z());
    }
  }
  return out;
}

// one pass of a running-sum box filter along a row or column
void box_line(float* line, int n, std::ptrdiff_t stride, int r, std::vector<double>& tmp) {
  tmp.resize(n);
  for (int i = 0; i < n; ++i) tmp[i] = line[i * stride];
  const auto at = [&](int i) { return tmp[std::max(0, std::min(i, n - 1))]; };
  double sum = 0.0;
  for (int i = -r; i <= r; ++i) sum += at(i);
  const double scale = 1.0 / (2 * r + 1);
  for (int i = 0; i < n; ++i) {
    line[i * stride] = static_cast<float>(sum * scale);
    sum += at(i + r + 1) - at(i - r);
  }
}

}  // namespace

Vec3 sun_direction() {
  return Vec3(0.25, -0.45, 0.86).normalized();
}

LightFrame fit_light_frame(const std::vector<GeomView>& geoms, double lowest_z, double margin_m) {
  LightFrame l;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const GeomView& g : geoms) {
    if (g.link < 0) continue;
    lo = lo.cwiseMin(g.pose.position - Vec3::Constant(extent(g)));
    hi = hi.cwiseMax(g.pose.position + Vec3::Constant(extent(g)));
  }
  if (!(lo.array() <= hi.array()).all()) return l;
  const Vec3 centre = 0.5 * (lo + hi);
  double radius = 0.0;
  for (const GeomView& g : geoms) {
    if (g.link >= 0) radius = std::max(radius, (g.pose.position - centre).norm() + extent(g));
  }
  // the view: from beyond the sphere toward the sun, map axes across the light
  const Vec3 sun = sun_direction();
  l.eye = centre + sun * (radius + kNearGapM);
  l.right = sun.cross(Vec3::UnitZ()).normalized();
  l.up = l.right.cross(-sun);
  l.half_size_m = radius + margin_m;
  // the far plane beyond the lowest receiver under every corner
  for (const Vec3& p : corners_at(l, lowest_z)) {
    l.depth_m = std::max(l.depth_m, (l.eye - p).dot(sun) + margin_m);
  }
  const Eigen::Matrix4d view = view_matrix(CameraView{l.eye, centre, l.up});
  l.view_projection = ortho(l.half_size_m, 0.0, l.depth_m) * view;
  l.valid = true;
  return l;
}

// each robot shape's bounding sphere, padded by the blur, swept along the sunlight from where
// it is down to lowest_z: the box corners of both ends
PixelRect shadow_rect(const std::vector<GeomView>& geoms, double lowest_z, double blur_m,
                      const CameraConfig& camera, const CameraView& view) {
  const Vec3 sun = sun_direction();
  std::vector<Vec3> corners;
  for (const GeomView& g : geoms) {
    if (g.link < 0) continue;
    const Vec3& top = g.pose.position;
    const double r = extent(g) + 2 * blur_m;
    for (const Vec3& end : {top, Vec3(top - sun * ((top.z() - lowest_z) / sun.z()))}) {
      for (int k = 0; k < 8; ++k)
        corners.push_back(end + r * Vec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1));
    }
  }
  return pixel_bounds(camera, view, corners);
}

std::vector<PixelRect> rects_around(const PixelRect& in, const PixelRect& whole) {
  const int x1 = in.x + in.width, y1 = in.y + in.height;
  const int wx1 = whole.x + whole.width, wy1 = whole.y + whole.height;
  const PixelRect parts[4] = {{whole.x, whole.y, whole.width, in.y - whole.y},
                              {whole.x, y1, whole.width, wy1 - y1},
                              {whole.x, in.y, in.x - whole.x, in.height},
                              {x1, in.y, wx1 - x1, in.height}};
  std::vector<PixelRect> out;
  for (const PixelRect& r : parts) {
    if (r.width > 0 && r.height > 0) out.push_back(r);
  }
  return out;
}

void sunlight_from_depths(const std::vector<float>& depths, double depth_m,
                          std::vector<float>& sunlight) {
  sunlight.resize(depths.size() / 2);
  const double per_unit = depth_m / kFadeM;
  for (size_t i = 0; i < sunlight.size(); ++i) {
    const double gap = depths[2 * i] - depths[2 * i + 1];
    sunlight[i] = gap > 0.0 ? static_cast<float>(std::exp(-gap * per_unit)) : 1.0f;
  }
}

// only the texels near a shadow: everything else is 1 and stays so
void blur_map(std::vector<float>& texels, int size, int radius_px) {
  if (radius_px <= 0) return;
  int x0 = size, x1 = -1, y0 = size, y1 = -1;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      if (texels[static_cast<size_t>(y) * size + x] >= 1.0f) continue;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
  if (x1 < 0) return;
  // two passes spread a shadow 2 radii; one more texel keeps the clamped ends at 1
  const int reach = 2 * radius_px + 1;
  x0 = std::max(0, x0 - reach), x1 = std::min(size - 1, x1 + reach);
  y0 = std::max(0, y0 - reach), y1 = std::min(size - 1, y1 + reach);
  std::vector<double> tmp;
  for (int pass = 0; pass < 2; ++pass) {
    for (int y = y0; y <= y1; ++y)
      box_line(&texels[static_cast<size_t>(y) * size + x0], x1 - x0 + 1, 1, radius_px, tmp);
    for (int x = x0; x <= x1; ++x)
      box_line(&texels[static_cast<size_t>(y0) * size + x], y1 - y0 + 1, size, radius_px, tmp);
  }
}

}  // namespace amosclimb::render
