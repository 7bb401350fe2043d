// The layout rebuilt from marker poses, the grid drawn from it and paths planned on it, in the
// thesis arena's layout (worlds/thesis-arena.yaml) with the map frame taken as the world's.
#include "core/navigate/planner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/navigate/layout.h"
#include "core/navigate/occupancy_grid.h"
#include "core/navigate/test_arena.h"

namespace otslam::navigate {
namespace {

TEST(Layout, WallLinesMeetAtTheArenaCorners) {
  const Layout layout = LayoutFromMarkers(testing::ThesisArena(), LayoutOptions{});
  ASSERT_EQ(layout.walls.size(), 4u);
  const std::vector<Eigen::Vector2d> corners = {{0, 0}, {2, 0}, {2, 1.2}, {0, 1.2}};
  for (const Segment& wall : layout.walls) {
    for (const Eigen::Vector2d& end : {wall.a, wall.b}) {
      double nearest = 1e9;
      for (const Eigen::Vector2d& c : corners) nearest = std::min(nearest, (end - c).norm());
      EXPECT_LT(nearest, 1e-9) << end.transpose();
    }
  }
  ASSERT_EQ(layout.boxes.size(), 3u);
  // Marker 3's box is the west box: centre (0.7, 0.6), side 0.2.
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : layout.boxes[1]) centre += p / 4;
  EXPECT_NEAR((centre - Eigen::Vector2d(0.7, 0.6)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((layout.boxes[1][0] - layout.boxes[1][2]).norm(), 0.2 * M_SQRT2, 1e-9);
}

TEST(Layout, NoisyMarkersStillCloseTheRoom) {
  std::vector<MapMarkerPose> markers = testing::ThesisArena();
  // A few centimetres and degrees off, as a map built by exploration is.
  const double dx[] = {0.02, -0.015, 0.01, -0.02, 0.025, 0.0, -0.01, 0.02, 0.015, -0.025};
  for (int k = 0; k < 10; ++k) {
    const Eigen::Vector2d p = markers[k].T_map_marker.translation().head<2>();
    const double yaw = map::MarkerFacingYaw(markers[k].T_map_marker) + dx[k];
    markers[k] = testing::Marker(k, 1, p.x() + dx[k], p.y() - dx[(k + 3) % 10], yaw);
  }
  const Layout layout = LayoutFromMarkers(markers, LayoutOptions{});
  EXPECT_EQ(layout.walls.size(), 4u);
  const OccupancyGrid grid(layout, GridOptions{});
  // Closed: nothing outside the room is reachable from inside.
  const Plan out = PlanPath(grid, {0.4, 0.3}, {2.5, 0.6}, PlanOptions{});
  EXPECT_FALSE(out.found);
}

TEST(OccupancyGrid, InflatesByTheRobotRadius) {
  const OccupancyGrid grid(LayoutFromMarkers(testing::ThesisArena(), LayoutOptions{}),
                           GridOptions{});
  const double need = GridOptions{}.robot_radius_m + GridOptions{}.safety_margin_m;
  EXPECT_TRUE(grid.SafeAt({1.0, 0.25}));    // 0.25 m from the south wall, 0.25 from the boxes
  EXPECT_FALSE(grid.SafeAt({1.0, 0.10}));   // 0.10 m from the south wall
  EXPECT_TRUE(grid.SafeAt({1.0, 0.60}));    // between the boxes: 0.20 m from each
  EXPECT_FALSE(grid.SafeAt({0.92, 0.60}));  // 0.12 m from the west box
  EXPECT_TRUE(grid.SafeAt({1.0, 0.60 - 0.1 - need - 0.02}));
  EXPECT_FALSE(grid.SafeAt({0.7, 0.6}));  // inside a box
  EXPECT_NEAR(grid.ClearanceAt({1.0, 0.2}), 0.2, 0.03);
  EXPECT_NEAR(grid.ClearanceAt({0.3, 0.6}), 0.3, 0.03);  // west wall 0.3, west box 0.3
}

TEST(Planner, ShortestSafePathAroundTheBoxes) {
  const OccupancyGrid grid(LayoutFromMarkers(testing::ThesisArena(), LayoutOptions{}),
                           GridOptions{});
  const Eigen::Vector2d start(0.35, 0.6), goal(1.65, 0.6);  // the boxes lie between them
  const Plan plan = PlanPath(grid, start, goal, PlanOptions{});
  ASSERT_TRUE(plan.found) << plan.why;
  for (const Eigen::Vector2d& p : plan.path) EXPECT_TRUE(grid.SafeAt(p)) << p.transpose();
  Eigen::Vector2d from = start;
  for (const Eigen::Vector2d& w : plan.waypoints) {
    EXPECT_TRUE(grid.SegmentSafe(from, w)) << from.transpose() << " -> " << w.transpose();
    EXPECT_LE((w - from).norm(), PlanOptions{}.max_leg_m + 1e-9);
    from = w;
  }
  EXPECT_EQ(plan.waypoints.back(), goal);
  // Around a box (north or south): at least 1.3 m, and no detour beyond a few tens of cm.
  EXPECT_GT(plan.length_m, 1.35);
  EXPECT_LT(plan.length_m, 1.8);
  EXPECT_LE(plan.waypoints.size(), 5u);
}

TEST(Planner, StraightWhenNothingIsInTheWay) {
  const OccupancyGrid grid(LayoutFromMarkers(testing::ThesisArena(), LayoutOptions{}),
                           GridOptions{});
  const Plan plan = PlanPath(grid, {0.3, 0.25}, {1.0, 0.25}, PlanOptions{});
  ASSERT_TRUE(plan.found) << plan.why;
  EXPECT_EQ(plan.waypoints.size(), 1u);
  EXPECT_NEAR(plan.length_m, 0.7, 1e-9);
}

TEST(Planner, RefusesAGoalInAnObstacleAndLeavesAWall) {
  const OccupancyGrid grid(LayoutFromMarkers(testing::ThesisArena(), LayoutOptions{}),
                           GridOptions{});
  const Plan into_box = PlanPath(grid, {0.3, 0.3}, {0.7, 0.6}, PlanOptions{});
  EXPECT_FALSE(into_box.found);
  EXPECT_NE(into_box.why.find("goal (70, 60) cm"), std::string::npos) << into_box.why;
  // The robot stopped 8 cm from the south wall: it first gets clear, then goes on.
  const Plan escape = PlanPath(grid, {1.0, 0.08}, {1.7, 0.3}, PlanOptions{});
  ASSERT_TRUE(escape.found) << escape.why;
  EXPECT_TRUE(grid.SafeAt(escape.waypoints.front()));
  EXPECT_LT((escape.waypoints.front() - Eigen::Vector2d(1.0, 0.08)).norm(), 0.12);
}

}  // namespace
}  // namespace otslam::navigate
