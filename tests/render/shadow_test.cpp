#include "render/shadow.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace amosclimb::render {
namespace {

GeomView ball(const Vec3& at, double radius, int link) {
  GeomView g;
  g.type = ShapeType::kSphere;
  g.radius = radius;
  g.pose = Pose{at, Quat::Identity()};
  g.link = link;
  return g;
}

TEST(Shadow, SunIsAUnitVectorFromAbove) {
  EXPECT_NEAR(sun_direction().norm(), 1.0, 1e-12);
  EXPECT_GT(sun_direction().z(), 0.5);
}

TEST(Shadow, NoRobotNoLightFrame) {
  EXPECT_FALSE(fit_light_frame({ball(Vec3(0, 0, 0.1), 0.1, -1)}, 0.0, 0.02).valid);
}

// every robot shape and the ground below it inside the map's clip box
TEST(Shadow, LightFrameHoldsTheRobotAndTheGroundUnderIt) {
  const std::vector<GeomView> robot = {ball(Vec3(0, 0, 0.2), 0.05, 0),
                                       ball(Vec3(0.3, 0.1, 0.1), 0.02, 1)};
  const LightFrame l = fit_light_frame(robot, 0.0, 0.02);
  ASSERT_TRUE(l.valid);
  const Vec3 sun = sun_direction();
  for (const GeomView& g : robot) {
    for (const Vec3& p :
         {g.pose.position, Vec3(g.pose.position - sun * (g.pose.position.z() / sun.z()))}) {
      const Eigen::Vector4d q = l.view_projection * p.homogeneous();
      EXPECT_LT(std::abs(q.x()), 1.0);
      EXPECT_LT(std::abs(q.y()), 1.0);
      EXPECT_LT(std::abs(q.z()), 1.0) << p.transpose();
    }
  }
}

TEST(Shadow, SunlightIsOneUnlessTheRobotIsNearerTheSun) {
  // receiver, robot per texel: none, robot behind the receiver, robot just in front
  const std::vector<float> depths = {0.5f, 1.0f, 0.5f, 0.6f, 0.5f, 0.485f};
  std::vector<float> sunlight;
  sunlight_from_depths(depths, 1.0, sunlight);
  ASSERT_EQ(sunlight.size(), 3u);
  EXPECT_EQ(sunlight[0], 1.0f);
  EXPECT_EQ(sunlight[1], 1.0f);
  EXPECT_NEAR(sunlight[2], std::exp(-1.0), 1e-5);  // 1.5 cm in front: 1/e
}

TEST(Shadow, BlurKeepsALitMapLitAndSpreadsAShadowKeepingItsSum) {
  const int size = 32;
  std::vector<float> lit(size * size, 1.0f);
  blur_map(lit, size, 3);
  for (float v : lit) EXPECT_EQ(v, 1.0f);
  std::vector<float> map(size * size, 1.0f);
  map[16 * size + 16] = 0.0f;
  blur_map(map, size, 2);
  const double missing = size * size - std::accumulate(map.begin(), map.end(), 0.0);
  EXPECT_NEAR(missing, 1.0, 1e-4);
  EXPECT_GT(map[16 * size + 16], 0.9f);
  EXPECT_LT(map[16 * size + 19], 1.0f);
  EXPECT_EQ(map[16 * size + 26], 1.0f);
}

TEST(Shadow, RectsAroundCoverTheRestOnce) {
  const PixelRect whole{0, 0, 100, 80}, inside{20, 10, 30, 40};
  const std::vector<PixelRect> parts = rects_around(inside, whole);
  EXPECT_EQ(parts.size(), 4u);
  int area = inside.width * inside.height;
  for (const PixelRect& r : parts) area += r.width * r.height;
  EXPECT_EQ(area, 100 * 80);
  EXPECT_TRUE(rects_around(whole, whole).empty());
}

TEST(Shadow, RectOnScreenHoldsTheShadowPoint) {
  CameraConfig c;
  c.kind = CameraConfig::kChase;
  c.width = 320;
  c.height = 240;
  const std::vector<GeomView> robot = {ball(Vec3(0, 0, 0.2), 0.05, 0)};
  const CameraView view = camera_view(c, Vec3(0, 0, 0.2));
  const PixelRect r = shadow_rect(robot, 0.0, 0.01, c, view);
  const Vec3 sun = sun_direction();
  double x = 0, y = 0;
  ASSERT_TRUE(project_to_pixel(c, view, Vec3(0, 0, 0.2) - sun * (0.2 / sun.z()), x, y));
  EXPECT_GE(x, r.x);
  EXPECT_LE(x, r.x + r.width);
  EXPECT_GE(c.height - y, r.y);
  EXPECT_LE(c.height - y, r.y + r.height);
  EXPECT_LT(r.width * r.height, c.width * c.height);
}

}  // namespace
}  // namespace amosclimb::render
