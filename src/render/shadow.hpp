#pragma once
// the robot's soft shadow, the parts without gl: where the light map looks from, which pixels
// the shadow can reach, and how the drawn depths become a blurred sunlight mask. only the
// robot casts: each light-map texel keeps the depth of the nearest receiver (ground, terrain,
// obstacle) and of the nearest robot part, so obstacles never shade the ground, and the blur
// of the mask is exact for a flat receiver.
#include <Eigen/Core>
#include <vector>

#include "amosclimb/core/vec.hpp"
#include "amosclimb/render/renderer.hpp"
#include "amosclimb/world/world.hpp"
#include "camera.hpp"

namespace amosclimb::render {

// unit vector toward the sun, in world coordinates
Vec3 sun_direction();

// an orthographic view along the sunlight around the robot's bounding sphere
struct LightFrame {
  bool valid = false;  // false without robot shapes: nothing casts a shadow
  Eigen::Matrix4d view_projection = Eigen::Matrix4d::Identity();  // world to map clip space
  Vec3 eye = Vec3::Zero();
  Vec3 right = Vec3::Zero(), up = Vec3::Zero();  // the map's axes, across the light
  double half_size_m = 0.0;  // the map spans +-half_size_m along right and up [m]
  double depth_m = 0.0;      // eye (near plane) to far plane [m]
};

// lowest_z: the lowest surface the shadow can fall on [m]; margin_m: room around the robot
// for the blur [m]
LightFrame fit_light_frame(const std::vector<GeomView>& geoms, double lowest_z, double margin_m);

// the pixels where the robot's shadow can fall on a surface above lowest_z: each robot shape's
// bounding sphere (padded by the blur, blur_m) swept along the sunlight down to lowest_z, seen
// by the camera; the whole image when some of it lies behind the eye
PixelRect shadow_rect(const std::vector<GeomView>& geoms, double lowest_z, double blur_m,
                      const CameraConfig& camera, const CameraView& view);

// the parts of `whole` outside `inside` as up to four rectangles
std::vector<PixelRect> rects_around(const PixelRect& inside, const PixelRect& whole);

// the sun on each texel's receiver from the two depths drawn there (receiver, robot; map depth
// units in [0, 1]): 1, or exp(-gap / 1.5 cm) where the robot lies a gap nearer the sun
void sunlight_from_depths(const std::vector<float>& depths, double depth_m,
                          std::vector<float>& sunlight);

// box blur of a square map, run twice along each axis (close to a gaussian of sigma ~ radius),
// clamped at the border
void blur_map(std::vector<float>& texels, int size, int radius_px);

}  // namespace amosclimb::render
