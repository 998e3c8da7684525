// rough ground: seeded value noise on a lattice of one wavelength, faded out at the border.
#include <algorithm>
#include <cmath>

#include "amosclimb/core/rng.hpp"
#include "terrain_detail.hpp"

namespace amosclimb {
namespace {

// a uniform draw in [0, 1) from the generator's raw bits (the same on every platform)
double unit(Rng& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double smooth(double t) {
  return t * t * (3.0 - 2.0 * t);
}

// lattice values, (kx + 2) x (ky + 2) of them, one per wavelength
struct Lattice {
  int nx = 0, ny = 0;
  std::vector<double> values;

  double at(double u, double v) const {
    const int i = std::min(static_cast<int>(u), nx - 2), j = std::min(static_cast<int>(v), ny - 2);
    const double fu = smooth(u - i), fv = smooth(v - j);
    const auto val = [&](int a, int b) { return values[static_cast<size_t>(b) * nx + a]; };
    const double lo = val(i, j) + fu * (val(i + 1, j) - val(i, j));
    const double hi = val(i, j + 1) + fu * (val(i + 1, j + 1) - val(i, j + 1));
    return lo + fv * (hi - lo);
  }
};

Lattice make_lattice(const RoughPiece& p) {
  Lattice l;
  l.nx = static_cast<int>(std::ceil(p.size_x / p.wavelength)) + 2;
  l.ny = static_cast<int>(std::ceil(p.size_y / p.wavelength)) + 2;
  Rng rng(mix_seed(p.seed, 0x726f756768ULL));  // "rough"
  l.values.resize(static_cast<size_t>(l.nx) * l.ny);
  for (double& v : l.values) v = unit(rng);
  return l;
}

// 0 at the border, 1 from one wavelength inside it
double fade(double d, double wavelength) {
  return smooth(std::clamp(d / wavelength, 0.0, 1.0));
}

}  // namespace

Heightfield rough_field(const RoughPiece& p) {
  Heightfield f;
  f.cell_m = p.cell;
  f.nx = static_cast<int>(std::lround(p.size_x / p.cell)) + 1;
  f.ny = static_cast<int>(std::lround(p.size_y / p.cell)) + 1;
  f.origin = Vec3(p.distance, -0.5 * (f.ny - 1) * p.cell, 0.0);
  const Lattice lattice = make_lattice(p);
  f.heights.resize(static_cast<size_t>(f.nx) * f.ny);
  const double wx = (f.nx - 1) * p.cell, wy = (f.ny - 1) * p.cell;
  for (int iy = 0; iy < f.ny; ++iy) {
    for (int ix = 0; ix < f.nx; ++ix) {
      const double x = ix * p.cell, y = iy * p.cell;
      const double border = std::min({x, wx - x, y, wy - y});
      const double h = lattice.at(x / p.wavelength, y / p.wavelength);
      f.heights[static_cast<size_t>(iy) * f.nx + ix] = p.amplitude * h * fade(border, p.wavelength);
    }
  }
  return f;
}

double field_top(const Heightfield& f, double x, double y) {
  const double u = (x - f.origin.x()) / f.cell_m, v = (y - f.origin.y()) / f.cell_m;
  if (u < 0 || v < 0 || u > f.nx - 1 || v > f.ny - 1) return -1e300;
  const int i = std::min(static_cast<int>(u), f.nx - 2),
            j = std::min(static_cast<int>(v), f.ny - 2);
  const auto h = [&](int a, int b) { return f.heights[static_cast<size_t>(b) * f.nx + a]; };
  return f.origin.z() + std::max({h(i, j), h(i + 1, j), h(i, j + 1), h(i + 1, j + 1)});
}

}  // namespace amosclimb
