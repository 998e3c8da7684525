#pragma once
// camera placement and projection as plain matrices (the renderer hands them to gl).
#include <Eigen/Core>
#include <vector>

#include "amosclimb/core/vec.hpp"
#include "amosclimb/render/renderer.hpp"

namespace amosclimb::render {

struct CameraView {
  Vec3 eye = Vec3::Zero();
  Vec3 target = Vec3::Zero();
  Vec3 up = Vec3::UnitZ();
};

// eye and target for a camera kind around the focus
CameraView camera_view(const CameraConfig& config, const Vec3& focus);

// world to eye coordinates (column-major like gl)
Eigen::Matrix4d view_matrix(const CameraView& view);
// eye to clip coordinates, perspective with the config's fov and aspect
Eigen::Matrix4d projection_matrix(const CameraConfig& config);

// pixel of a world point, origin top-left; false when behind the eye
bool project_to_pixel(const CameraConfig& config, const CameraView& view, const Vec3& point,
                      double& px, double& py);

// pixels in gl's convention (origin bottom left)
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

// the pixels around the points' images, two of slack, clipped to the image; the whole image
// when a point lies behind the eye, none without points
PixelRect pixel_bounds(const CameraConfig& config, const CameraView& view,
                       const std::vector<Vec3>& points);

}  // namespace amosclimb::render
