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
  EXPECT_TRUE(changes.Observe(pose, seen, markers, layout, StraightAhead(), relocalise).empty());
  EXPECT_EQ(markers.size(), 13u);  // one stop is not enough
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

}  // namespace
}  // namespace otslam::navigate
