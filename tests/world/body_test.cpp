// the standing body against models/amos2/README.md (table i as read there).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "amosclimb/world/world.hpp"
#include "scenes.hpp"

namespace amosclimb {
namespace {

// the values models/amos2/README.md states for the standing robot [m]
constexpr double kBellyClearance = 0.0479;  // ground to the trunk's underside
constexpr double kFrontHeight = 0.1191;     // ground to the top of the front segment
constexpr double kTolerance = 0.002;

struct Extent {
  double low = 1e9, high = -1e9;
};

// lowest and highest corner of a link's box shapes in the world
Extent box_extent(const World& w, int link) {
  Extent e;
  const Pose p = w.link_pose(link);
  for (const auto& s : w.model().links[link].shapes) {
    if (s.type != ShapeType::kBox) continue;
    for (int c = 0; c < 8; ++c) {
      const Vec3 h = 0.5 * s.size;
      const Vec3 corner((c & 1 ? 1 : -1) * h.x(), (c & 2 ? 1 : -1) * h.y(),
                        (c & 4 ? 1 : -1) * h.z());
      const double z = p.apply(s.origin.apply(corner)).z();
      e.low = std::min(e.low, z);
      e.high = std::max(e.high, z);
    }
  }
  return e;
}

TEST(StandingBody, BellyClearanceAndFrontHeightAreTheReadmes) {
  auto w = test::standing_world();
  test::settle(*w, 2.0);
  const RobotModel& m = w->model();
  const Extent rear = box_extent(*w, m.link_index("trunk_rear"));
  const Extent front = box_extent(*w, m.link_index("trunk_front"));
  const double belly = std::min(rear.low, front.low);
  RecordProperty("belly_clearance", std::to_string(belly));
  RecordProperty("front_height", std::to_string(front.high));
  RecordProperty("tc_height", std::to_string(w->link_pose(m.link_index("R1_coxa")).position.z()));
  EXPECT_NEAR(belly, kBellyClearance, kTolerance);
  EXPECT_NEAR(front.high, kFrontHeight, kTolerance);
}

}  // namespace
}  // namespace amosclimb
