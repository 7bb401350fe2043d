// Synthetic scenes for the map fix: known markers on two walls, a robot whose dead reckoning is
// off, and the detections a perfect detector would report from its true pose (or a detector
// that reads far facings wrong).
#include "core/localise/map_fix.h"

#include <gtest/gtest.h>

#include "core/localise/wall_marker_for_tests.h"

namespace otslam::localise {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Four ID-1 markers 0.8 m apart on the wall x = 3 (facing -x), one ID-2 marker on a box.
std::vector<KnownMarker> Room() {
  std::vector<KnownMarker> known;
  for (int i = 0; i < 4; ++i) known.push_back({i, 1, WallMarker(3.0, -1.2 + 0.8 * i, 0.13, M_PI)});
  known.push_back({4, 2, WallMarker(2.0, 0.5, 0.13, -M_PI / 2.0)});
  return known;
}

std::vector<markers::MarkerDetection> SeenFrom(const geometry::Pose2& robot, double pan_rad,
                                               const std::vector<KnownMarker>& markers) {
  const Eigen::Isometry3d T_map_camera = CameraPose(robot, CameraMount{}, pan_rad);
  std::vector<markers::MarkerDetection> out;
  for (const KnownMarker& m : markers) {
    markers::MarkerDetection d;
    d.points.fill(Eigen::Vector2d::Zero());
    d.id = m.id;
    d.T_camera_marker = T_map_camera.inverse() * m.T_map_marker;
    if (d.T_camera_marker.translation().z() > 0.1) out.push_back(d);
  }
  return out;
}

PoseBelief Prior(const geometry::Pose2& pose, double position_sd_m, double yaw_sd_rad) {
  return {pose, position_sd_m, yaw_sd_rad};
}

TEST(FixAgainstMap, TwoMarkersFindTheTruePoseFromAPoorPrior) {
  const geometry::Pose2 truth{1.0, 0.1, 5.0 * kDeg};
  const std::vector<KnownMarker> known = Room();
  const std::vector<markers::MarkerDetection> seen = SeenFrom(truth, 0.0, known);
  ASSERT_GE(seen.size(), 2u);
  const std::optional<MapFix> fix = FixAgainstMap(Prior({1.06, 0.05, 1.0 * kDeg}, 0.08, 6 * kDeg),
                                                  seen, CameraMount{}, 0.0, known, {});
  ASSERT_TRUE(fix);
  // The prior still pulls a little (its 8 cm against the sightings' 3-7 cm each).
  EXPECT_NEAR(fix->belief.pose.x, truth.x, 0.01);
  EXPECT_NEAR(fix->belief.pose.y, truth.y, 0.01);
  EXPECT_NEAR(geometry::WrapAngle(fix->belief.pose.yaw - truth.yaw), 0.0, 0.5 * kDeg);
  EXPECT_LT(fix->belief.position_sd_m, 0.08);
  EXPECT_LT(fix->belief.yaw_sd_rad, 6 * kDeg);
  EXPECT_EQ(fix->matches.size(), seen.size());
}

// A far marker's facing read 6 degrees off: taking its pose as the camera's (eq. 3.4) would put
// the robot 2.2 m x 0.1 rad = 22 cm sideways; the fit weighs that facing by its range and
// keeps the robot within a few centimetres of dead reckoning's good guess.
TEST(FixAgainstMap, AFarMarkersWrongFacingDoesNotThrowTheRobotSideways) {
  const geometry::Pose2 truth{0.8, 0.4, 0.0};
  std::vector<KnownMarker> known = {{0, 1, WallMarker(3.0, 0.4, 0.13, M_PI)}};
  std::vector<markers::MarkerDetection> seen = SeenFrom(truth, 0.0, known);
  ASSERT_EQ(seen.size(), 1u);
  const Eigen::Vector3d t = seen[0].T_camera_marker.translation();
  seen[0].T_camera_marker.linear() =
      Eigen::AngleAxisd(6.0 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix() *
      seen[0].T_camera_marker.linear();
  seen[0].T_camera_marker.translation() = t;
  const std::optional<MapFix> fix = FixAgainstMap(Prior({0.83, 0.38, 1.0 * kDeg}, 0.05, 3 * kDeg),
                                                  seen, CameraMount{}, 0.0, known, {});
  ASSERT_TRUE(fix);
  EXPECT_NEAR(fix->belief.pose.x, truth.x, 0.025);
  EXPECT_NEAR(fix->belief.pose.y, truth.y, 0.05);
  EXPECT_NEAR(fix->belief.pose.yaw, truth.yaw, 3 * kDeg);
}

// Dead reckoning lost 25 cm and 12 degrees after an evasion: its uncertainty widens the gate, so
// the markers in view are found again.
TEST(FixAgainstMap, TheGateGrowsWithTheUncertainty) {
  const geometry::Pose2 truth{1.5, -0.3, 10.0 * kDeg};
  const std::vector<KnownMarker> known = Room();
  const std::vector<markers::MarkerDetection> seen = SeenFrom(truth, 0.3, known);
  const geometry::Pose2 guess{1.35, -0.5, 22.0 * kDeg};
  const std::optional<MapFix> fix =
      FixAgainstMap(Prior(guess, 0.12, 10 * kDeg), seen, CameraMount{}, 0.3, known, {});
  ASSERT_TRUE(fix);
  EXPECT_NEAR(fix->belief.pose.x, truth.x, 0.02);
  EXPECT_NEAR(fix->belief.pose.y, truth.y, 0.02);
}

// A marker that has moved since it was mapped (or one mistaken for another) disagrees with the
// others: it is left out, the fit comes from the rest.
TEST(FixAgainstMap, AMarkerThatDisagreesIsLeftOut) {
  const geometry::Pose2 truth{1.0, 0.1, 0.0};
  std::vector<KnownMarker> known = Room();
  const std::vector<markers::MarkerDetection> seen = SeenFrom(truth, 0.0, known);
  known[2].T_map_marker.translation().y() += 0.30;  // the map has it 30 cm off
  const std::optional<MapFix> fix = FixAgainstMap(Prior({1.05, 0.12, 2 * kDeg}, 0.1, 5 * kDeg),
                                                  seen, CameraMount{}, 0.0, known, {});
  ASSERT_TRUE(fix);
  for (const auto& [detection, key] : fix->matches) EXPECT_NE(key, 2);
  EXPECT_NEAR(fix->belief.pose.y, truth.y, 0.01);
}

TEST(FixAgainstMap, NothingPairsNothingIsFixed) {
  const std::vector<KnownMarker> known = Room();
  const std::vector<markers::MarkerDetection> seen = SeenFrom({1.0, 0.1, 0.0}, 0.0, known);
  std::vector<KnownMarker> other_ids = known;
  for (KnownMarker& k : other_ids) k.id = 3;
  EXPECT_FALSE(
      FixAgainstMap(Prior({1.0, 0.1, 0.0}, 0.05, 0.05), seen, CameraMount{}, 0.0, other_ids, {}));
  EXPECT_FALSE(
      FixAgainstMap(Prior({1.0, 0.1, 0.0}, 0.05, 0.05), {}, CameraMount{}, 0.0, known, {}));
}

TEST(MapFixOptions, ChecksItsFields) {
  std::string why;
  EXPECT_TRUE(MapFixOptions{}.IsValid(&why));
  MapFixOptions o;
  o.max_gate_m = 0.1;  // below min_gate_m
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("max_gate_m"), std::string::npos);
}

}  // namespace
}  // namespace otslam::localise
