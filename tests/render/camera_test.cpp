#include "render/camera.hpp"

#include <gtest/gtest.h>

namespace amosclimb::render {
namespace {

const Vec3 kFocus(1.0, 0.5, 0.2);

CameraConfig config(CameraConfig::Kind kind) {
  CameraConfig c;
  c.kind = kind;
  c.width = 640;
  c.height = 480;
  return c;
}

TEST(Camera, SideLooksAlongPlusYFromTheRight) {
  const CameraView v = camera_view(config(CameraConfig::kSide), kFocus);
  const Vec3 dir = (v.target - v.eye).normalized();
  EXPECT_LT(v.eye.y(), kFocus.y());
  EXPECT_NEAR(dir.x(), 0.0, 1e-12);
  EXPECT_GT(dir.y(), 0.99);
}

TEST(Camera, ChaseSitsBehindAndAbove) {
  const CameraView v = camera_view(config(CameraConfig::kChase), kFocus);
  EXPECT_LT(v.eye.x(), kFocus.x());
  EXPECT_GT(v.eye.z(), kFocus.z());
  EXPECT_NEAR(v.eye.y(), kFocus.y(), 1e-12);
}

TEST(Camera, FrontLooksBackFromPlusX) {
  const CameraView v = camera_view(config(CameraConfig::kFront), kFocus);
  EXPECT_GT(v.eye.x(), kFocus.x());
  EXPECT_LT((v.target - v.eye).x(), 0.0);
}

TEST(Camera, TrackAimsAtTheTrunkFromAFixedOffset) {
  const CameraConfig c = config(CameraConfig::kTrack);
  const CameraView here = camera_view(c, kFocus);
  const CameraView there = camera_view(c, kFocus + Vec3(0.7, 0.1, 0.05));
  EXPECT_EQ(here.target, kFocus);
  EXPECT_NEAR((here.eye - kFocus).norm(), c.track_distance_m, 1e-12);
  EXPECT_LT(here.eye.y(), kFocus.y());
  EXPECT_TRUE((there.eye - here.eye).isApprox(Vec3(0.7, 0.1, 0.05), 1e-12));
  // side aims ahead of the trunk instead
  EXPECT_GT(camera_view(config(CameraConfig::kSide), kFocus).target.x(), kFocus.x());
}

TEST(Camera, TargetProjectsToTheImageCentre) {
  for (auto kind :
       {CameraConfig::kSide, CameraConfig::kChase, CameraConfig::kFront, CameraConfig::kTrack}) {
    const CameraConfig c = config(kind);
    const CameraView v = camera_view(c, kFocus);
    double x = 0, y = 0;
    ASSERT_TRUE(project_to_pixel(c, v, v.target, x, y));
    EXPECT_NEAR(x, 320.0, 1e-9);
    EXPECT_NEAR(y, 240.0, 1e-9);
  }
}

TEST(Camera, UpIsUpInTheImage) {
  const CameraConfig c = config(CameraConfig::kSide);
  const CameraView v = camera_view(c, kFocus);
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  ASSERT_TRUE(project_to_pixel(c, v, v.target, x0, y0));
  ASSERT_TRUE(project_to_pixel(c, v, v.target + Vec3(0.1, 0, 0.1), x1, y1));
  EXPECT_LT(y1, y0);  // higher in the world is nearer the top row
  EXPECT_GT(x1, x0);  // +x runs to the right in the side view
}

TEST(Camera, PointBehindTheEyeIsNotProjected) {
  const CameraConfig c = config(CameraConfig::kChase);
  const CameraView v = camera_view(c, kFocus);
  double x = 0, y = 0;
  EXPECT_FALSE(project_to_pixel(c, v, v.eye - (v.target - v.eye), x, y));
}

}  // namespace
}  // namespace amosclimb::render
