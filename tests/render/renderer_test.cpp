#include "amosclimb/render/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "amosclimb/core/error.hpp"
#include "amosclimb/model/urdf_loader.hpp"
#include "amosclimb/world/world.hpp"
#include "render/camera.hpp"
#include "render/shadow.hpp"
#include "test_paths.hpp"

namespace amosclimb {
namespace {

enum class Part { kSky, kGround, kObstacle, kRobot, kDark };

// nearest palette hue; lighting scales a colour, so hue (rgb / sum) identifies it
Part classify(const Image& img, int x, int y, const Palette& p) {
  const std::uint8_t* px = &img.rgb[(static_cast<size_t>(y) * img.width + x) * 3];
  const double sum = px[0] + px[1] + px[2];
  if (sum < 30) return Part::kDark;
  const auto dist = [&](const Rgb& c) {
    const double cs = c.r + c.g + c.b;
    return std::hypot(px[0] / sum - c.r / cs, px[1] / sum - c.g / cs, px[2] / sum - c.b / cs);
  };
  const std::pair<const Rgb*, Part> entries[] = {{&p.sky, Part::kSky},
                                                 {&p.ground_light, Part::kGround},
                                                 {&p.ground_dark, Part::kGround},
                                                 {&p.obstacle, Part::kObstacle},
                                                 {&p.trunk_rear, Part::kRobot},
                                                 {&p.trunk_front, Part::kRobot},
                                                 {&p.coxa, Part::kRobot},
                                                 {&p.femur, Part::kRobot},
                                                 {&p.tibia, Part::kRobot},
                                                 {&p.foot, Part::kRobot}};
  Part best = Part::kDark;
  double best_d = 1e9;
  for (const auto& [colour, part] : entries) {
    if (dist(*colour) < best_d) {
      best_d = dist(*colour);
      best = part;
    }
  }
  return best;
}

// how many pixels of a (2r+1)^2 window around (cx, cy) show the part
int count_part(const Image& img, double cx, double cy, int r, Part part, const Palette& p) {
  int n = 0;
  for (int y = static_cast<int>(cy) - r; y <= static_cast<int>(cy) + r; ++y) {
    for (int x = static_cast<int>(cx) - r; x <= static_cast<int>(cx) + r; ++x) {
      if (x >= 0 && y >= 0 && x < img.width && y < img.height && classify(img, x, y, p) == part)
        ++n;
    }
  }
  return n;
}

// summed rgb of a (2r+1)^2 window around (cx, cy)
long brightness(const Image& img, double cx, double cy, int r) {
  long sum = 0;
  for (int y = static_cast<int>(cy) - r; y <= static_cast<int>(cy) + r; ++y) {
    for (int x = static_cast<int>(cx) - r; x <= static_cast<int>(cx) + r; ++x) {
      const std::uint8_t* px = &img.rgb[(static_cast<size_t>(y) * img.width + x) * 3];
      sum += px[0] + px[1] + px[2];
    }
  }
  return sum;
}

// how many pixels two images of one size differ in
int differing_pixels(const Image& a, const Image& b) {
  int n = 0;
  for (size_t i = 0; i < a.rgb.size(); i += 3) {
    n += a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2];
  }
  return n;
}

// amos ii with straight legs, hovering 0.2 m up, a box 0.35 m ahead
class RenderScene : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { model_ = new RobotModel(load_urdf(test::amos2_urdf())); }
  static void TearDownTestSuite() { delete model_; }

  void SetUp() override {
    box_.size = Vec3(0.3, 0.6, 0.15);
    box_.center = Vec3(0.5, 0.0, 0.075);
    const std::vector<double> angles(model_->joints.size(), 0.0);
    world_ = std::make_unique<World>(*model_, WorldConfig{}, ServoConfig{},
                                     std::vector<BoxObstacle>{box_},
                                     Pose{Vec3(0, 0, 0.2), Quat::Identity()}, angles);
    focus_ = world_->link_pose(model_->link_index("trunk_rear")).position;
  }

  CameraConfig camera(CameraConfig::Kind kind) const {
    CameraConfig c;
    c.kind = kind;
    c.width = 320;
    c.height = 240;
    return c;
  }

  static RobotModel* model_;
  BoxObstacle box_;
  std::unique_ptr<World> world_;
  Vec3 focus_;
};

RobotModel* RenderScene::model_ = nullptr;

TEST_F(RenderScene, ImageHasTheCameraSize) {
  Renderer r(*model_, camera(CameraConfig::kSide));
  const Image img = r.render(world_->geoms(), focus_, "");
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 240);
  EXPECT_EQ(img.rgb.size(), 320u * 240u * 3u);
}

TEST_F(RenderScene, SideViewShowsRobotObstacleSkyAndGround) {
  const CameraConfig c = camera(CameraConfig::kSide);
  Renderer r(*model_, c);
  const Image img = r.render(world_->geoms(), focus_, "");
  const Palette& p = r.palette();
  const render::CameraView view = render::camera_view(c, focus_);
  double x = 0, y = 0;
  ASSERT_TRUE(render::project_to_pixel(c, view, focus_ + Vec3(-0.06, 0, 0), x, y));
  EXPECT_GT(count_part(img, x, y, 2, Part::kRobot, p), 20) << "at " << x << "," << y;
  ASSERT_TRUE(render::project_to_pixel(c, view, box_.center + Vec3(0, -0.3, 0), x, y));
  EXPECT_EQ(count_part(img, x, y, 2, Part::kObstacle, p), 25) << "at " << x << "," << y;
  EXPECT_EQ(count_part(img, 160, 3, 2, Part::kSky, p), 25);
  EXPECT_EQ(count_part(img, 160, 236, 2, Part::kGround, p), 25);
}

// a 3 m wide step: the side camera stands inside its width, so the step is cut open beside
// the robot and shows its profile instead of its near face
TEST_F(RenderScene, SideViewCutsAWideStepOpen) {
  BoxObstacle step;
  step.size = Vec3(1.2, 3.0, 0.15);
  step.center = Vec3(1.1, 0.0, 0.075);
  const std::vector<double> angles(model_->joints.size(), 0.0);
  World world(*model_, WorldConfig{}, ServoConfig{}, {step},
              Pose{Vec3(0, 0, 0.2), Quat::Identity()}, angles);
  CameraConfig c = camera(CameraConfig::kSide);
  c.height = 180;
  Renderer r(*model_, c);
  const Image img = r.render(world.geoms(), focus_, "");
  const render::CameraView view = render::camera_view(c, focus_);
  const double cut_y = focus_.y() - c.side_cut_m;
  double x = 0, y = 0;
  ASSERT_TRUE(render::project_to_pixel(c, view, Vec3(1.0, cut_y, 0.07), x, y));
  EXPECT_EQ(count_part(img, x, y, 2, Part::kObstacle, r.palette()), 25)
      << "section at " << x << "," << y;
  // inside the step but nearer than the cut: the ground shows through
  ASSERT_TRUE(render::project_to_pixel(c, view, Vec3(0.8, -0.8, 0.04), x, y));
  ASSERT_TRUE(x > 2 && x < c.width - 3 && y > 2 && y < c.height - 3) << x << "," << y;
  EXPECT_EQ(count_part(img, x, y, 2, Part::kGround, r.palette()), 25)
      << "near part at " << x << "," << y;
  // uncut, the near face hides that ground
  c.side_cut_m = 0.0;
  Renderer whole(*model_, c);
  const Image uncut = whole.render(world.geoms(), focus_, "");
  EXPECT_EQ(count_part(uncut, x, y, 2, Part::kObstacle, r.palette()), 25);
}

TEST_F(RenderScene, SkyIsTheClearColour) {
  Renderer r(*model_, camera(CameraConfig::kSide));
  const Image img = r.render(world_->geoms(), focus_, "");
  const std::uint8_t* px = &img.rgb[(2 * 320 + 300) * 3];
  EXPECT_NEAR(px[0], 0.60 * 255, 1.0);
  EXPECT_NEAR(px[1], 0.75 * 255, 1.0);
  EXPECT_NEAR(px[2], 0.92 * 255, 1.0);
}

TEST_F(RenderScene, ChaseAndFrontViewsCentreOnTheTrunk) {
  for (auto kind : {CameraConfig::kChase, CameraConfig::kFront}) {
    const CameraConfig c = camera(kind);
    Renderer r(*model_, c);
    const Image img = r.render(world_->geoms(), focus_, "");
    EXPECT_GT(count_part(img, 160, 120, 2, Part::kRobot, r.palette()), 20) << "camera " << kind;
  }
}

TEST_F(RenderScene, ChaseViewSeesTheBoxBeyondTheRobot) {
  const CameraConfig c = camera(CameraConfig::kChase);
  Renderer r(*model_, c);
  const Image img = r.render(world_->geoms(), focus_, "");
  double x = 0, y = 0;
  ASSERT_TRUE(render::project_to_pixel(c, render::camera_view(c, focus_),
                                       box_.center + Vec3(0.1, 0.2, 0.075), x, y));
  EXPECT_EQ(count_part(img, x, y, 2, Part::kObstacle, r.palette()), 25) << "at " << x << "," << y;
}

TEST_F(RenderScene, SameSceneGivesIdenticalBytes) {
  Renderer a(*model_, camera(CameraConfig::kSide));
  const Image first = a.render(world_->geoms(), focus_, "T=1.00 S");
  const Image again = a.render(world_->geoms(), focus_, "T=1.00 S");
  Renderer b(*model_, camera(CameraConfig::kSide));
  const Image fresh = b.render(world_->geoms(), focus_, "T=1.00 S");
  EXPECT_TRUE(first.rgb == again.rgb);
  EXPECT_TRUE(first.rgb == fresh.rgb);
}

TEST_F(RenderScene, TwoRenderersTakeTurnsWithoutMixing) {
  Renderer side(*model_, camera(CameraConfig::kSide));
  Renderer chase(*model_, camera(CameraConfig::kChase));
  const Image s1 = side.render(world_->geoms(), focus_, "");
  const Image c1 = chase.render(world_->geoms(), focus_, "");
  const Image s2 = side.render(world_->geoms(), focus_, "");
  EXPECT_TRUE(s1.rgb == s2.rgb);
  EXPECT_FALSE(s1.rgb == c1.rgb);
}

TEST_F(RenderScene, OverlayOnlyTouchesTheTopLeft) {
  Renderer r(*model_, camera(CameraConfig::kSide));
  const Image plain = r.render(world_->geoms(), focus_, "");
  const Image text = r.render(world_->geoms(), focus_, "T=2.50 S CLIMBED");
  int changed = 0, outside = 0;
  for (int y = 0; y < plain.height; ++y) {
    for (int x = 0; x < plain.width; ++x) {
      const size_t i = (static_cast<size_t>(y) * plain.width + x) * 3;
      if (plain.rgb[i] == text.rgb[i] && plain.rgb[i + 1] == text.rgb[i + 1] &&
          plain.rgb[i + 2] == text.rgb[i + 2])
        continue;
      ++changed;
      if (y > 20 || x > 120) ++outside;
    }
  }
  EXPECT_GT(changed, 50);
  EXPECT_EQ(outside, 0);
}

TEST_F(RenderScene, EmptySceneIsSkyAndGround) {
  Renderer r(*model_, camera(CameraConfig::kSide));
  const Image img = r.render({}, focus_, "");
  std::map<Part, int> counts;
  for (int y = 0; y < img.height; y += 4) {
    for (int x = 0; x < img.width; x += 4) ++counts[classify(img, x, y, r.palette())];
  }
  EXPECT_EQ(counts[Part::kRobot], 0);
  EXPECT_EQ(counts[Part::kObstacle], 0);
  EXPECT_GT(counts[Part::kSky], 0);
  EXPECT_GT(counts[Part::kGround], 0);
}

// seen from high behind: the trunk's shadow along the sunlight on the ground, beside it not
TEST_F(RenderScene, TheGroundUnderTheTrunkIsInItsShadow) {
  CameraConfig c = camera(CameraConfig::kChase);
  c.elevation_deg = 70.0;
  Renderer lit(*model_, c);
  ShadingConfig no_shadows;
  no_shadows.shadows = false;
  Renderer unlit(*model_, c, no_shadows);
  const Image img = lit.render(world_->geoms(), focus_, "");
  const Image plain = unlit.render(world_->geoms(), focus_, "");
  // a point of the trunk's axis behind the middle legs, whose shadows lie elsewhere
  Vec3 trunk = focus_;
  for (const GeomView& g : world_->geoms()) {
    if (g.link == model_->link_index("trunk_rear")) trunk = g.pose.position - Vec3(0.12, 0, 0);
  }
  const Vec3 sun = render::sun_direction();
  const Vec3 under = trunk - sun * (trunk.z() / sun.z());
  const Vec3 beside = Vec3(trunk.x(), trunk.y() - 0.5, 0.0);
  const render::CameraView view = render::camera_view(c, focus_);
  double ux = 0, uy = 0, bx = 0, by = 0;
  ASSERT_TRUE(render::project_to_pixel(c, view, under, ux, uy));
  ASSERT_TRUE(render::project_to_pixel(c, view, beside, bx, by));
  EXPECT_EQ(count_part(img, ux, uy, 2, Part::kGround, lit.palette()), 25) << ux << "," << uy;
  EXPECT_LT(brightness(img, ux, uy, 2), 0.6 * brightness(plain, ux, uy, 2));
  EXPECT_LT(brightness(img, ux, uy, 2), brightness(img, bx, by, 2));
  EXPECT_NEAR(brightness(img, bx, by, 2), brightness(plain, bx, by, 2), 25);
}

TEST_F(RenderScene, ShadowsStayOffTheSky) {
  Renderer r(*model_, camera(CameraConfig::kSide));
  const Image img = r.render(world_->geoms(), focus_, "");
  EXPECT_EQ(count_part(img, 160, 3, 2, Part::kSky, r.palette()), 25);
  EXPECT_GT(r.last_times().draw_s, 0.0);
  EXPECT_GT(r.last_times().shadow_s, 0.0);
}

// each shape kind alone in front of the camera changes the picture
TEST_F(RenderScene, EveryShapeTypeRenders) {
  const CameraConfig c = camera(CameraConfig::kChase);
  Renderer r(*model_, c);
  const Image empty = r.render({}, focus_, "");
  for (ShapeType type : {ShapeType::kBox, ShapeType::kCapsule, ShapeType::kSphere}) {
    for (int link : {-1, 0}) {
      GeomView g;
      g.type = type;
      g.size = Vec3(0.1, 0.1, 0.1);
      g.radius = 0.05;
      g.length = 0.1;
      g.pose = Pose{focus_, Quat::Identity()};
      g.link = link;
      const Image img = r.render({g}, focus_, "");
      EXPECT_GT(differing_pixels(img, empty), 200) << "type " << static_cast<int>(type);
    }
  }
}

// a 2 m x 2 m hill ahead of the robot: the terrain changes the picture of the flat ground
TEST_F(RenderScene, AHeightfieldRenders) {
  const CameraConfig c = camera(CameraConfig::kChase);
  Renderer r(*model_, c);
  const Image flat = r.render(world_->geoms(), focus_, "");
  HeightfieldView hill;
  hill.origin = Vec3(0.2, -1.0, 0.0);
  hill.cell_m = 0.1;
  hill.nx = 21;
  hill.ny = 21;
  for (int iy = 0; iy < hill.ny; ++iy) {
    for (int ix = 0; ix < hill.nx; ++ix) {
      const double dx = (ix - 10) * 0.1, dy = (iy - 10) * 0.1;
      hill.heights.push_back(0.3 * std::exp(-(dx * dx + dy * dy) / 0.2));
    }
  }
  r.set_heightfields({hill});
  const Image hilly = r.render(world_->geoms(), focus_, "");
  EXPECT_GT(differing_pixels(flat, hilly), 2000);
  // cleared again, the flat picture comes back
  r.set_heightfields({});
  EXPECT_TRUE(r.render(world_->geoms(), focus_, "").rgb == flat.rgb);
}

TEST_F(RenderScene, AMalformedHeightfieldIsAnError) {
  Renderer r(*model_, camera(CameraConfig::kSide));
  HeightfieldView bad;
  bad.nx = 3;
  bad.ny = 2;
  bad.heights = {0, 0, 0, 0, 0};
  try {
    r.set_heightfields({bad});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "render: error: heightfield 0: 5 heights for nx * ny = 6");
  }
}

TEST_F(RenderScene, SupersampledImageHasTheCameraSizeAndRepeats) {
  ShadingConfig aa;
  aa.supersample = 2;
  Renderer r(*model_, camera(CameraConfig::kSide), aa);
  Renderer single(*model_, camera(CameraConfig::kSide));
  const Image a = r.render(world_->geoms(), focus_, "");
  const Image b = r.render(world_->geoms(), focus_, "");
  EXPECT_EQ(a.width, 320);
  EXPECT_EQ(a.height, 240);
  EXPECT_TRUE(a.rgb == b.rgb);
  EXPECT_FALSE(a.rgb == single.render(world_->geoms(), focus_, "").rgb);
}

TEST_F(RenderScene, RejectsABadSupersample) {
  ShadingConfig aa;
  aa.supersample = 3;
  try {
    Renderer r(*model_, camera(CameraConfig::kSide), aa);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "render: error: supersample must be 1 or 2, got 3");
  }
}

TEST_F(RenderScene, RejectsATinyImage) {
  CameraConfig c = camera(CameraConfig::kSide);
  c.width = 5;
  try {
    Renderer r(*model_, c);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "render: error: image size 5x240 outside 16..8192 px");
  }
}

}  // namespace
}  // namespace amosclimb
