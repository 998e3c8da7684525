#pragma once
// camera placement and projection as plain matrices (the renderer hands them to gl).
#include <Eigen/Core>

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

}  // namespace amosclimb::render
