// Change detection on exact constellations of the thesis arena's markers: a change needs its
// confirmations, and a box whose marker went missing stays an obstacle.
#include "core/navigate/change_detection.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/navigate/test_arena.h"

namespace otslam::navigate {
namespace {

// The markers of `keys` as seen from `pose`, in the robot's frame (the others unread).
std::vector<SeenMarker> Sightings(const geometry::Pose2& pose,
                                  const std::vector<MapMarkerPose>& markers,
                                  const std::vector<int>& keys) {
  std::vector<SeenMarker> seen;
  for (const MapMarkerPose& m : markers) {
    if (std::find(keys.begin(), keys.end(), m.key) == keys.end()) continue;
    const Eigen::Isometry3d T_base_marker = pose.ToIsometry3().inverse() * m.T_map_marker;
    seen.push_back({m.id, 1, 0.0, T_base_marker.translation().norm(), T_base_marker});
  }
  return seen;
}

ViewModel StraightAhead() {
  ViewModel view;
  view.mount.forward_m = view.mount.pan_axis_forward_m = 0.06;
  view.mount.height_m = 0.13;
  view.pans_rad = {0.0};
  return view;
}

TEST(ChangeDetector, AMissingMarkerIsConfirmedAndItsBoxStaysAnObstacle) {
  // From the south-west, facing east: P1, P2, P3 and the east box's ID 2 (key 10) are in view;
  // ID 2 is not seen.
  std::vector<MapMarkerPose> markers = testing::ThesisArena();
  const Layout layout = LayoutFromMarkers(markers, LayoutOptions{});
  const geometry::Pose2 pose{0.35, 0.30, 0.0};
  const std::vector<SeenMarker> seen = Sightings(pose, markers, {1, 2, 3});
  ChangeDetector changes(ChangeOptions{});
  const RelocaliseOptions relocalise;
  for (int stop = 0; stop < 2; ++stop) {  // a detector may miss a marker: two stops are not enough
    EXPECT_TRUE(changes.Observe(pose, seen, markers, layout, StraightAhead(), relocalise).empty());
    EXPECT_EQ(markers.size(), 13u);
  }
  const std::vector<MapChange> confirmed =
      changes.Observe(pose, seen, markers, layout, StraightAhead(), relocalise);
  ASSERT_EQ(confirmed.size(), 1u);
  EXPECT_EQ(confirmed[0].kind, MapChange::Kind::kMissing);
  EXPECT_EQ(confirmed[0].key, 10);
  EXPECT_EQ(markers.size(), 12u);
  // The marker left the map, not its box: the planner still keeps clear of it.
  const Layout after = LayoutFromMarkers(changes.ObstacleMarkers(markers), LayoutOptions{});
  EXPECT_EQ(after.boxes.size(), layout.boxes.size());
  EXPECT_LT(LayoutFromMarkers(markers, LayoutOptions{}).boxes.size(), layout.boxes.size());
}

TEST(ChangeDetector, SeeingTheMarkerInPlaceCancelsTheVotesThatItIsMissing) {
  std::vector<MapMarkerPose> markers = testing::ThesisArena();
  const Layout layout = LayoutFromMarkers(markers, LayoutOptions{});
  const geometry::Pose2 pose{0.35, 0.30, 0.0};
  ChangeDetector changes(ChangeOptions{});
  const RelocaliseOptions relocalise;
  const auto observe = [&](const std::vector<int>& keys) {
    return changes.Observe(pose, Sightings(pose, markers, keys), markers, layout, StraightAhead(),
                           relocalise);
  };
  EXPECT_TRUE(observe({1, 2, 3}).empty());
  EXPECT_TRUE(observe({1, 2, 3}).empty());
  EXPECT_TRUE(observe({1, 2, 3, 10}).empty());  // there after all
  EXPECT_TRUE(observe({1, 2, 3}).empty());
  EXPECT_TRUE(observe({1, 2, 3}).empty());
  EXPECT_EQ(markers.size(), 13u);
  EXPECT_TRUE(changes.changes().empty());
}

// The east box's marker (key 10, ID 2) seen `shift` from where the map has it and turned by
// `turn_rad` about the vertical, from the south-west, at every stop.
std::vector<MapChange> SeenShifted(const Eigen::Vector2d& shift, int stops, double turn_rad = 0.0) {
  std::vector<MapMarkerPose> markers = testing::ThesisArena();
  const Layout layout = LayoutFromMarkers(markers, LayoutOptions{});
  std::vector<MapMarkerPose> world = markers;
  for (MapMarkerPose& m : world) {
    if (m.key != 10) continue;
    m.T_map_marker.translation().head<2>() += shift;
    m.T_map_marker.linear() =
        Eigen::AngleAxisd(turn_rad, Eigen::Vector3d::UnitZ()) * m.T_map_marker.linear();
  }
  const geometry::Pose2 pose{0.35, 0.30, 0.0};
  ChangeDetector changes(ChangeOptions{});
  for (int stop = 0; stop < stops; ++stop) {
    changes.Observe(pose, Sightings(pose, world, {1, 2, 3, 10}), markers, layout, StraightAhead(),
                    RelocaliseOptions{});
  }
  return changes.changes();
}

TEST(ChangeDetector, AMarkerSeenElsewhereAtTwoStopsMoved) {
  EXPECT_TRUE(SeenShifted({0.0, -0.30}, 1).empty());
  const std::vector<MapChange> found = SeenShifted({0.0, -0.30}, 2);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].kind, MapChange::Kind::kMoved);
  EXPECT_EQ(found[0].key, 10);
  EXPECT_NEAR((found[0].to - found[0].from).norm(), 0.30, 1e-6);
}

TEST(ChangeDetector, AMarkerSeenPoorlyCloseToItsPlaceNeitherMovedNorWentMissing) {
  // 10 cm off and its face turned 60 degrees (beyond the match's facing gate): a poor view of
  // the same marker.
  EXPECT_TRUE(SeenShifted({0.0, -0.10}, 4, M_PI / 3).empty());
}

}  // namespace
}  // namespace otslam::navigate
