#pragma once
// off-screen rendering of a world's collision shapes into an rgb image; no gl types here.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "amosclimb/model/robot_model.hpp"
#include "amosclimb/world/world.hpp"

namespace amosclimb {

// where the camera sits relative to the focus (the trunk position). side and track both look
// along +y from the robot's right: side aims a little ahead of the trunk and cuts wide
// obstacles open beside it to show the step's profile; track keeps the trunk in the image
// centre from a fixed offset and draws everything whole
struct CameraConfig {
  enum Kind { kSide, kChase, kFront, kTrack };
  Kind kind = kSide;
  int width = 1280;              // [px]
  int height = 720;              // [px]
  double fov_deg = 45.0;         // vertical field of view [deg]
  double distance_m = 1.4;       // chase and front: eye to focus [m]
  double elevation_deg = 25.0;   // chase and front: eye above the focus, seen from it [deg]
  double side_distance_m = 1.6;  // side: eye to target [m]
  double side_cut_m = 0.4;       // side: obstacles cut open this far on the camera's side of the
                            // focus, so a wide step shows its profile; <= 0 keeps them whole [m]
  double side_elevation_deg = 5.0;    // side: a little from above [deg]
  double lead_m = 0.25;               // side: look this far ahead of the focus along +x [m]
  double track_distance_m = 2.0;      // track: eye to focus, beyond a 3 m wide step's edge [m]
  double track_elevation_deg = 10.0;  // track: eye above the focus, seen from it [deg]
  double near_m = 0.05;               // clip planes [m]
  double far_m = 60.0;
};

// how the picture is made, apart from where it is seen from
struct ShadingConfig {
  int supersample = 1;           // anti-aliasing: each pixel the mean of n x n samples, 1 or 2
  bool shadows = true;           // the robot's soft shadow from the sun
  double shadow_blur_m = 0.012;  // about half the width of the shadow's soft edge [m]
  int shadow_map_px = 128;       // side of the square light map around the robot [px]
};

// a grid of heights drawn as terrain, checkered like the ground
struct HeightfieldView {
  Vec3 origin = Vec3::Zero();   // world position of sample (0, 0) at height 0 [m]
  double cell_m = 0.1;          // sample spacing along x and y [m]
  int nx = 0;                   // samples along x, at least 2
  int ny = 0;                   // samples along y, at least 2
  std::vector<double> heights;  // nx * ny, heights[iy * nx + ix] above origin.z [m]
};

// a linear colour, each channel in [0, 1]
struct Rgb {
  float r = 0, g = 0, b = 0;
};

// the scene's colours; lighting only scales them, so their hues stay apart
struct Palette {
  Rgb sky{0.60f, 0.75f, 0.92f};
  Rgb ground_light{0.62f, 0.66f, 0.56f};
  Rgb ground_dark{0.46f, 0.49f, 0.41f};
  Rgb obstacle{0.80f, 0.45f, 0.20f};
  Rgb trunk_rear{0.15f, 0.25f, 0.70f};
  Rgb trunk_front{0.20f, 0.45f, 0.75f};
  Rgb coxa{0.80f, 0.15f, 0.15f};
  Rgb femur{0.90f, 0.75f, 0.10f};
  Rgb tibia{0.20f, 0.65f, 0.30f};
  Rgb foot{0.60f, 0.20f, 0.60f};
  Rgb other{0.50f, 0.50f, 0.50f};  // a robot link none of the above names match
  Rgb text{1.0f, 1.0f, 1.0f};
  Rgb text_shadow{0.0f, 0.0f, 0.0f};
};

// 8-bit rgb, rows top to bottom
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3
};

// wall time of the last render, by stage [s]
struct RenderTimes {
  double draw_s = 0.0;      // drawing, until the gl work is done (the light map included)
  double shadow_s = 0.0;    // of draw_s: the light map drawn, read, blurred and uploaded
  double readback_s = 0.0;  // the gl buffer copied into the rgb image
};

// one off-screen gl context with its own framebuffer; not thread-safe, one per thread
class Renderer {
 public:
  // throws amosclimb::Error for a bad camera or shading, or when no context can be made
  Renderer(const RobotModel& model, const CameraConfig& camera, const ShadingConfig& shading = {},
           const Palette& palette = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // draws the shapes seen from the camera around focus; overlay_text (may be empty) goes
  // in the top-left corner
  Image render(const std::vector<GeomView>& geoms, const Vec3& focus,
               const std::string& overlay_text);

  // terrain drawn in every later frame, shaded by the robot's shadow like the ground;
  // replaces the earlier set; throws amosclimb::Error for a malformed grid
  void set_heightfields(const std::vector<HeightfieldView>& fields);

  const CameraConfig& camera() const;
  const ShadingConfig& shading() const;
  const Palette& palette() const;
  const RenderTimes& last_times() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// draws text in the top-left corner with the built-in bitmap font (digits, letters, ".:=-/()% ")
void draw_overlay(Image& image, const std::string& text, const Palette& palette = {});

}  // namespace amosclimb
