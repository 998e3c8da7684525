// tessellation of the unit shapes and of heightfields.
#include "mesh.hpp"

#include <cmath>

namespace amosclimb::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::uint32_t add_vertex(Mesh& m, double x, double y, double z, double nx, double ny, double nz,
                         double stretch) {
  const auto f = [](double v) { return static_cast<float>(v); };
  m.vertices.push_back(Vertex{{f(x), f(y), f(z)}, {f(nx), f(ny), f(nz)}, f(stretch)});
  return static_cast<std::uint32_t>(m.vertices.size() - 1);
}

void add_triangle(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  m.indices.insert(m.indices.end(), {a, b, c});
}

// a b c d counter-clockwise
void add_quad(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  add_triangle(m, a, b, c);
  add_triangle(m, a, c, d);
}

// one hemisphere (sign +1 the top) as rings from the equator up to a pole; returns the index
// of its equator ring's first vertex
std::uint32_t add_hemisphere(Mesh& m, int slices, int stacks, int sign) {
  const std::uint32_t first = static_cast<std::uint32_t>(m.vertices.size());
  for (int j = 0; j < stacks; ++j) {
    const double lat = 0.5 * kPi * j / stacks;
    for (int i = 0; i < slices; ++i) {
      const double lon = 2.0 * kPi * i / slices;
      const double x = std::cos(lat) * std::cos(lon), y = std::cos(lat) * std::sin(lon);
      const double z = sign * std::sin(lat);
      add_vertex(m, x, y, z, x, y, z, 0.5 * sign);
    }
  }
  const std::uint32_t pole = add_vertex(m, 0, 0, sign, 0, 0, sign, 0.5 * sign);
  const auto at = [&](int j, int i) { return first + j * slices + (i % slices); };
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const std::uint32_t a = at(j, i), b = at(j, i + 1);
      const std::uint32_t c = j + 1 < stacks ? at(j + 1, i + 1) : pole;
      const std::uint32_t d = j + 1 < stacks ? at(j + 1, i) : pole;
      // seen from outside the top runs a b c d, the bottom the mirror
      if (sign > 0) {
        add_triangle(m, a, b, c);
        if (c != d) add_triangle(m, a, c, d);
      } else {
        add_triangle(m, a, c, b);
        if (c != d) add_triangle(m, a, d, c);
      }
    }
  }
  return first;
}

}  // namespace

Mesh unit_box() {
  Mesh m;
  // each face: normal axis, sign; corners counter-clockwise seen from outside
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const double us[4] = {-0.5, 0.5, 0.5, -0.5}, vs[4] = {-0.5, -0.5, 0.5, 0.5};
      std::uint32_t corner[4];
      for (int k = 0; k < 4; ++k) {
        const int kk = sign > 0 ? k : 3 - k;
        double p[3], n[3] = {0, 0, 0};
        p[axis] = 0.5 * sign;
        p[u] = us[kk];
        p[v] = vs[kk];
        n[axis] = sign;
        corner[k] = add_vertex(m, p[0], p[1], p[2], n[0], n[1], n[2], 0.0);
      }
      add_quad(m, corner[0], corner[1], corner[2], corner[3]);
    }
  }
  return m;
}

Mesh unit_capsule(int slices, int cap_stacks) {
  Mesh m;
  const std::uint32_t top = add_hemisphere(m, slices, cap_stacks, +1);
  const std::uint32_t bottom = add_hemisphere(m, slices, cap_stacks, -1);
  // the wall joins the two equators
  for (int i = 0; i < slices; ++i) {
    const std::uint32_t b0 = bottom + i, b1 = bottom + (i + 1) % slices;
    const std::uint32_t t0 = top + i, t1 = top + (i + 1) % slices;
    add_quad(m, b0, b1, t1, t0);
  }
  return m;
}

Mesh unit_quad() {
  Mesh m;
  const double xs[4] = {-0.5, 0.5, 0.5, -0.5}, ys[4] = {-0.5, -0.5, 0.5, 0.5};
  for (int k = 0; k < 4; ++k) add_vertex(m, xs[k], ys[k], 0, 0, 0, 1, 0.0);
  add_quad(m, 0, 1, 2, 3);
  return m;
}

Mesh heightfield_mesh(const HeightfieldView& f) {
  Mesh m;
  const auto h = [&](int ix, int iy) {
    ix = std::max(0, std::min(ix, f.nx - 1));
    iy = std::max(0, std::min(iy, f.ny - 1));
    return f.heights[static_cast<size_t>(iy) * f.nx + ix];
  };
  for (int iy = 0; iy < f.ny; ++iy) {
    for (int ix = 0; ix < f.nx; ++ix) {
      // slopes by central differences (one-sided at the border)
      const double dx = (h(ix + 1, iy) - h(ix - 1, iy)) /
                        (f.cell_m * (std::min(ix + 1, f.nx - 1) - std::max(ix - 1, 0)));
      const double dy = (h(ix, iy + 1) - h(ix, iy - 1)) /
                        (f.cell_m * (std::min(iy + 1, f.ny - 1) - std::max(iy - 1, 0)));
      const double len = std::sqrt(dx * dx + dy * dy + 1.0);
      add_vertex(m, f.origin.x() + ix * f.cell_m, f.origin.y() + iy * f.cell_m,
                 f.origin.z() + h(ix, iy), -dx / len, -dy / len, 1.0 / len, 0.0);
    }
  }
  for (int iy = 0; iy + 1 < f.ny; ++iy) {
    for (int ix = 0; ix + 1 < f.nx; ++ix) {
      const std::uint32_t a = iy * f.nx + ix;
      add_quad(m, a, a + 1, a + 1 + f.nx, a + f.nx);
    }
  }
  return m;
}

}  // namespace amosclimb::render
