// terrain pieces -> oriented boxes (the rough piece -> a heightfield, rough.cpp).
#include "amosclimb/terrain/terrain.hpp"

#include <algorithm>
#include <cmath>

#include "terrain_detail.hpp"

namespace amosclimb {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kBuried = 0.05;  // a slope starts this far (along it) below the ground [m]

BoxObstacle box(const Vec3& size, const Vec3& center, const Quat& rotation = Quat::Identity()) {
  BoxObstacle b;
  b.size = size;
  b.center = center;
  b.rotation = rotation;
  return b;
}

// a box standing on the ground from x0 to x1, centred on y = 0
BoxObstacle ground_box(double x0, double x1, double width, double height) {
  return box(Vec3(x1 - x0, width, height), Vec3((x0 + x1) / 2, 0.0, height / 2));
}

void add_step(const StepPiece& p, std::vector<BoxObstacle>& out) {
  out.push_back(ground_box(p.distance, p.distance + p.depth, p.width, p.height));
}

void add_stairs(const StairsPiece& p, std::vector<BoxObstacle>& out) {
  for (int i = 0; i < p.count; ++i) {
    const double x0 = p.distance + i * p.run;
    const double x1 = x0 + p.run + (i + 1 == p.count ? p.top : 0.0);
    out.push_back(ground_box(x0, x1, p.width, (i + 1) * p.rise));
  }
}

void add_gap(const GapPiece& p, std::vector<BoxObstacle>& out) {
  out.push_back(ground_box(p.distance - p.before, p.distance, p.lateral, p.depth));
  const double far = p.distance + p.width;
  out.push_back(ground_box(far, far + p.after, p.lateral, p.depth));
}

// a slab whose top face runs from (x, z) along the slope (rising for sign +1, falling for -1);
// thick enough that its bottom is below the ground everywhere under the slope
BoxObstacle slope_slab(double x, double z, double angle, double sign, double length_x, double width,
                       double rise) {
  const double along = length_x / std::cos(angle) + kBuried;
  const double thick = rise * std::cos(angle) + 0.02;
  const double start = sign > 0 ? -kBuried : 0.0;  // the rising slab starts under the ground
  const double mid = start + along / 2;
  const Vec3 dir(std::cos(angle), 0.0, sign * std::sin(angle));
  const Vec3 normal(-sign * std::sin(angle), 0.0, std::cos(angle));
  const Vec3 top_centre = Vec3(x, 0.0, z) + mid * dir;
  const Quat turn(Eigen::AngleAxisd(-sign * angle, Vec3::UnitY()));
  return box(Vec3(along, width, thick), top_centre - 0.5 * thick * normal, turn);
}

void add_ramp(const RampPiece& p, std::vector<BoxObstacle>& out) {
  const double a = p.angle_deg * kDeg;
  const double rise = p.length * std::tan(a);
  out.push_back(slope_slab(p.distance, 0.0, a, +1, p.length, p.width, rise));
  const double top_end = p.distance + p.length + p.top;
  if (p.top > 0) out.push_back(ground_box(p.distance + p.length, top_end, p.width, rise));
  if (p.down) out.push_back(slope_slab(top_end, rise, a, -1, p.length, p.width, rise));
}

void add_box(const BoxPiece& p, std::vector<BoxObstacle>& out) {
  const Vec3 r = p.rpy_deg * kDeg;
  out.push_back(box(p.size, p.position, quat_from_rpy(r.x(), r.y(), r.z())));
}

// the top of a box straight below (x, y, from above), or -inf when the vertical misses it
double box_top(const BoxObstacle& b, double x, double y) {
  constexpr double kFrom = 100.0;
  const Mat3 rt = b.rotation.toRotationMatrix().transpose();
  const Vec3 o = rt * (Vec3(x, y, kFrom) - b.center);
  const Vec3 d = rt * Vec3(0, 0, -1);
  double t0 = -1e300, t1 = 1e300;
  for (int k = 0; k < 3; ++k) {
    const double h = 0.5 * b.size[k];
    if (std::abs(d[k]) < 1e-12) {
      if (std::abs(o[k]) > h) return -1e300;
      continue;
    }
    const double ta = (-h - o[k]) / d[k], tb = (h - o[k]) / d[k];
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  return t0 <= t1 ? kFrom - t0 : -1e300;
}

}  // namespace

const char* piece_type(const TerrainShape& shape) {
  static const char* names[] = {"step", "stairs", "gap", "ramp", "box", "rough"};
  return names[shape.index()];
}

TerrainGeometry build_terrain(const std::vector<TerrainPiece>& pieces) {
  TerrainGeometry t;
  for (size_t i = 0; i < pieces.size(); ++i) {
    const TerrainPiece& piece = pieces[i];
    const std::string name = std::string(piece_type(piece.shape)) + "[" + std::to_string(i) + "]";
    const size_t first = t.boxes.size();
    std::visit(
        [&](const auto& p) {
          using P = std::decay_t<decltype(p)>;
          if constexpr (std::is_same_v<P, StepPiece>) add_step(p, t.boxes);
          if constexpr (std::is_same_v<P, StairsPiece>) add_stairs(p, t.boxes);
          if constexpr (std::is_same_v<P, GapPiece>) add_gap(p, t.boxes);
          if constexpr (std::is_same_v<P, RampPiece>) add_ramp(p, t.boxes);
          if constexpr (std::is_same_v<P, BoxPiece>) add_box(p, t.boxes);
          if constexpr (std::is_same_v<P, RoughPiece>) t.heightfields.push_back(rough_field(p));
        },
        piece.shape);
    for (size_t b = first; b < t.boxes.size(); ++b) {
      t.boxes[b].name = name;
      t.boxes[b].friction = piece.friction;
    }
    if (std::holds_alternative<RoughPiece>(piece.shape)) {
      t.heightfields.back().name = name;
      t.heightfields.back().friction = piece.friction;
    }
  }
  return t;
}

Footprint piece_footprint(const TerrainShape& shape) {
  return std::visit(
      [](const auto& p) -> Footprint {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, StepPiece>)
          return {p.distance, p.distance + p.depth, -p.width / 2, p.width / 2};
        if constexpr (std::is_same_v<P, StairsPiece>)
          return {p.distance, p.distance + p.count * p.run + p.top, -p.width / 2, p.width / 2};
        if constexpr (std::is_same_v<P, GapPiece>)
          return {p.distance - p.before, p.distance + p.width + p.after, -p.lateral / 2,
                  p.lateral / 2};
        if constexpr (std::is_same_v<P, RampPiece>)
          return {p.distance, p.distance + p.length * (p.down ? 2 : 1) + p.top, -p.width / 2,
                  p.width / 2};
        if constexpr (std::is_same_v<P, RoughPiece>)
          return {p.distance, p.distance + p.size_x, -p.size_y / 2, p.size_y / 2};
        return {};  // a free box has none: it may stand on anything
      },
      shape);
}

double terrain_height(const TerrainGeometry& terrain, double x, double y) {
  double top = 0.0;
  for (const BoxObstacle& b : terrain.boxes) top = std::max(top, box_top(b, x, y));
  for (const Heightfield& f : terrain.heightfields) top = std::max(top, field_top(f, x, y));
  return top;
}

}  // namespace amosclimb
