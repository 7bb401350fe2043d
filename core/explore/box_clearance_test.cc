#include "core/explore/box_clearance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/localise/wall_marker_for_tests.h"

namespace otslam::explore {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Seed 14 of scenarios/l-room-loop.yaml on session 12's final tree, as built (map.json; the map
// frame's origin is P5 on the east wall): node 2, the marker O2c on box b4's west face, placed
// from the south wall, and photo 44, the first stop after the evasion at the east wall, the
// robot heading north between the wall and the box. Its left side touched the box's corner
// 5 s later.
const localise::KnownMarker kO2c{2, 2, localise::WallMarker(0.5943, -0.5653, 0.13, -32.8 * kDeg)};
const geometry::Pose2 kPhoto44{0.2967, -0.1244, -1.5112};

TEST(BoxClearance, TheBoxBehindAMappedMarkerIsNearTheSideOfThePathPastIt) {
  const std::array<double, 2> gaps = BoxGapsBesidePath(kPhoto44, {kO2c}, {});
  // Left: within the 10 cm the lateral adjust keeps (the map's box corner 2.2 cm off the side).
  EXPECT_GT(gaps[0], 0.0);
  EXPECT_LT(gaps[0], 0.05);
  EXPECT_EQ(gaps[1], std::numeric_limits<double>::infinity());
}

TEST(BoxClearance, WallMarkersAndBoxesBehindOrBeyondTheReachDoNotCount) {
  const double inf = std::numeric_limits<double>::infinity();
  localise::KnownMarker wall = kO2c;
  wall.id = 1;
  EXPECT_EQ(BoxGapsBesidePath(kPhoto44, {wall}, {})[0], inf);
  // Turned about: the box is behind the robot.
  const geometry::Pose2 back{kPhoto44.x, kPhoto44.y, kPhoto44.yaw + M_PI};
  EXPECT_EQ(BoxGapsBesidePath(back, {kO2c}, {})[0], inf);
  EXPECT_EQ(BoxGapsBesidePath(back, {kO2c}, {})[1], inf);
  // 0.3 m farther south: the box is more than the reach ahead.
  const geometry::Pose2 before = kPhoto44 * geometry::Pose2{-0.30, 0.0, 0.0};
  EXPECT_EQ(BoxGapsBesidePath(before, {kO2c}, {})[0], inf);
  BoxClearanceOptions far;
  far.reach_m = 0.70;
  EXPECT_LT(BoxGapsBesidePath(before, {kO2c}, far)[0], 0.05);
}

}  // namespace
}  // namespace otslam::explore
