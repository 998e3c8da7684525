#pragma once
// the renderer's input checks (no gl): each throws amosclimb::Error naming the bad value.
#include "amosclimb/render/renderer.hpp"

namespace amosclimb::render {

constexpr int kMaxImageSize = 8192;  // [px], supersampled included

void check_camera(const CameraConfig& camera, int supersample);
void check_shading(const ShadingConfig& shading);
void check_heightfield(const HeightfieldView& field, size_t index);

}  // namespace amosclimb::render
