// camera placement: side, track, chase and front views around the trunk.
#include "camera.hpp"

#include <algorithm>
#include <cmath>

namespace amosclimb::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

double rad(double deg) {
  return deg * kPi / 180.0;
}

}  // namespace

CameraView camera_view(const CameraConfig& c, const Vec3& focus) {
  CameraView v;
  const double d = c.kind == CameraConfig::kSide ? c.side_distance_m : c.distance_m;
  switch (c.kind) {
    case CameraConfig::kTrack: {
      // from the robot's right at a fixed offset, aimed at the trunk itself
      const double el = rad(c.track_elevation_deg);
      v.target = focus;
      v.eye =
          focus + Vec3(0, -c.track_distance_m * std::cos(el), c.track_distance_m * std::sin(el));
      break;
    }
    case CameraConfig::kSide: {
      // from the robot's right, looking along +y at the step profile
      const double el = rad(c.side_elevation_deg);
      v.target = focus + Vec3(c.lead_m, 0, 0);
      v.eye = v.target + Vec3(0, -d * std::cos(el), d * std::sin(el));
      break;
    }
    case CameraConfig::kChase: {
      // behind and above the trunk, looking along +x
      const double el = rad(c.elevation_deg);
      v.target = focus;
      v.eye = focus + Vec3(-d * std::cos(el), 0, d * std::sin(el));
      break;
    }
    case CameraConfig::kFront: {
      // ahead of the robot, looking back along -x
      const double el = rad(c.elevation_deg);
      v.target = focus;
      v.eye = focus + Vec3(d * std::cos(el), 0, d * std::sin(el));
      break;
    }
  }
  return v;
}

Eigen::Matrix4d view_matrix(const CameraView& v) {
  const Vec3 f = (v.target - v.eye).normalized();
  const Vec3 s = f.cross(v.up).normalized();
  const Vec3 u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(v.eye);
  m(1, 3) = -u.dot(v.eye);
  m(2, 3) = f.dot(v.eye);
  return m;
}

Eigen::Matrix4d projection_matrix(const CameraConfig& c) {
  const double t = 1.0 / std::tan(rad(c.fov_deg) / 2.0);
  const double aspect = static_cast<double>(c.width) / c.height;
  const double n = c.near_m, f = c.far_m;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (f + n) / (n - f);
  p(2, 3) = 2.0 * f * n / (n - f);
  p(3, 2) = -1.0;
  return p;
}

bool project_to_pixel(const CameraConfig& c, const CameraView& v, const Vec3& point, double& px,
                      double& py) {
  const Eigen::Vector4d clip = projection_matrix(c) * view_matrix(v) * point.homogeneous();
  if (clip.w() <= 0) return false;
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  px = (x + 1.0) * 0.5 * c.width;
  py = (1.0 - y) * 0.5 * c.height;
  return true;
}

PixelRect pixel_bounds(const CameraConfig& c, const CameraView& v,
                       const std::vector<Vec3>& points) {
  if (points.empty()) return PixelRect{};
  double x0 = 1e30, x1 = -1e30, y0 = 1e30, y1 = -1e30;
  for (const Vec3& p : points) {
    double px = 0, py = 0;
    if (!project_to_pixel(c, v, p, px, py)) return PixelRect{0, 0, c.width, c.height};
    x0 = std::min(x0, px), x1 = std::max(x1, px);
    y0 = std::min(y0, py), y1 = std::max(y1, py);
  }
  // rows from the top turned into gl's rows from the bottom
  const auto clamp = [](double value, int hi) {
    return static_cast<int>(std::max(0.0, std::min(value, static_cast<double>(hi))));
  };
  PixelRect r;
  r.x = clamp(std::floor(x0) - 2, c.width);
  r.y = clamp(c.height - std::ceil(y1) - 2, c.height);
  r.width = clamp(std::ceil(x1) + 2, c.width) - r.x;
  r.height = clamp(c.height - std::floor(y0) + 2, c.height) - r.y;
  return r;
}

}  // namespace amosclimb::render
