// tessellation of the unit shapes and the ground checker.
#include "mesh.hpp"

#include <cmath>

namespace amosclimb::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

void push(std::vector<float>& out, double x, double y, double z) {
  out.push_back(static_cast<float>(x));
  out.push_back(static_cast<float>(y));
  out.push_back(static_cast<float>(z));
}

// two triangles a b c, a c d with one shared normal
void quad(Mesh& m, const double* a, const double* b, const double* c, const double* d,
          const double* n) {
  for (const double* p : {a, b, c, a, c, d}) {
    push(m.vertices, p[0], p[1], p[2]);
    push(m.normals, n[0], n[1], n[2]);
  }
}

// a point on the unit sphere at longitude u, latitude v (both radians)
void sphere_point(double u, double v, double* p) {
  p[0] = std::cos(v) * std::cos(u);
  p[1] = std::cos(v) * std::sin(u);
  p[2] = std::sin(v);
}

}  // namespace

Mesh unit_box() {
  Mesh m;
  // each face: normal axis, sign; corners counter-clockwise seen from outside
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      double n[3] = {0, 0, 0};
      n[axis] = sign;
      double c[4][3];
      const double us[4] = {-0.5, 0.5, 0.5, -0.5}, vs[4] = {-0.5, -0.5, 0.5, 0.5};
      for (int k = 0; k < 4; ++k) {
        const int kk = sign > 0 ? k : 3 - k;
        c[k][axis] = 0.5 * sign;
        c[k][u] = us[kk];
        c[k][v] = vs[kk];
      }
      quad(m, c[0], c[1], c[2], c[3], n);
    }
  }
  return m;
}

Mesh unit_sphere(int slices, int stacks) {
  Mesh m;
  for (int j = 0; j < stacks; ++j) {
    const double v0 = -kPi / 2 + kPi * j / stacks, v1 = -kPi / 2 + kPi * (j + 1) / stacks;
    for (int i = 0; i < slices; ++i) {
      const double u0 = 2 * kPi * i / slices, u1 = 2 * kPi * (i + 1) / slices;
      double a[3], b[3], c[3], d[3];
      sphere_point(u0, v0, a);
      sphere_point(u1, v0, b);
      sphere_point(u1, v1, c);
      sphere_point(u0, v1, d);
      // on the unit sphere the normal is the point itself
      for (const double* p : {a, b, c, a, c, d}) {
        push(m.vertices, p[0], p[1], p[2]);
        push(m.normals, p[0], p[1], p[2]);
      }
    }
  }
  return m;
}

Mesh unit_cylinder(int slices) {
  Mesh m;
  for (int i = 0; i < slices; ++i) {
    const double u0 = 2 * kPi * i / slices, u1 = 2 * kPi * (i + 1) / slices;
    const double c0 = std::cos(u0), s0 = std::sin(u0), c1 = std::cos(u1), s1 = std::sin(u1);
    const double a[3] = {c0, s0, -0.5}, b[3] = {c1, s1, -0.5}, c[3] = {c1, s1, 0.5},
                 d[3] = {c0, s0, 0.5};
    const double n0[3] = {c0, s0, 0}, n1[3] = {c1, s1, 0};
    const double* normal_of[6] = {n0, n1, n1, n0, n1, n0};
    const double* corner[6] = {a, b, c, a, c, d};
    for (int k = 0; k < 6; ++k) {
      push(m.vertices, corner[k][0], corner[k][1], corner[k][2]);
      push(m.normals, normal_of[k][0], normal_of[k][1], normal_of[k][2]);
    }
  }
  return m;
}

Mesh checker_ground(double half_extent, double tile, const Rgb& light, const Rgb& dark) {
  Mesh m;
  const int n = static_cast<int>(std::ceil(half_extent / tile));
  const double up[3] = {0, 0, 1};
  for (int iy = -n; iy < n; ++iy) {
    for (int ix = -n; ix < n; ++ix) {
      const double x0 = ix * tile, x1 = x0 + tile, y0 = iy * tile, y1 = y0 + tile;
      const double a[3] = {x0, y0, 0}, b[3] = {x1, y0, 0}, c[3] = {x1, y1, 0}, d[3] = {x0, y1, 0};
      quad(m, a, b, c, d, up);
      const Rgb& col = ((ix + iy) % 2 == 0) ? light : dark;
      for (int k = 0; k < 6; ++k) push(m.colours, col.r, col.g, col.b);
    }
  }
  return m;
}

}  // namespace amosclimb::render
