#include "core/mission/evaluate.h"

#include <gtest/gtest.h>

namespace otslam::mission {
namespace {

Eigen::Isometry3d At(double x, double y, double yaw = 0.0) {
  return geometry::Pose2{x, y, yaw}.ToIsometry3();
}

std::vector<MarkerPose> Arena() {
  return {{1, At(0.0, 0.6)},
          {1, At(2.0, 0.3)},
          {1, At(1.0, 0.0)},
          {1, At(0.7, 1.2)},
          {2, At(1.2, 0.5)}};
}

TEST(Evaluate, ThroughTheOriginsTruePoseWithoutFitting) {
  const std::vector<MarkerPose> truth = Arena();
  // The map's frame: anchored on the first marker, rotated by 90 degrees.
  const Eigen::Isometry3d T_world_map = At(0.0, 0.6, M_PI / 2.0);
  std::vector<MarkerPose> map;
  for (const MarkerPose& m : truth) map.push_back({m.id, T_world_map.inverse() * m.pose});
  // One marker 3 cm off, one spurious, one mapped twice (2 cm from its first node).
  map[1].pose = map[1].pose * Eigen::Translation3d(0.0, 0.03, 0.0);
  map.push_back({3, At(5.0, 5.0)});
  map.push_back({map[2].id, map[2].pose * Eigen::Translation3d(0.02, 0.0, 0.0)});
  for (size_t k = 0; k < map.size(); ++k) map[k].key = 10 + static_cast<int>(k);
  const std::vector<StampedPose> true_path = {{0.0, {0.5, 0.6, 0.0}}, {2.0, {1.5, 0.6, 0.0}}};
  std::vector<StampedPose> estimate = {
      {1.0, geometry::Pose2::FromIsometry3(T_world_map.inverse() * At(1.0, 0.64))}};
  const Evaluation e = Evaluate(map, estimate, T_world_map, truth, true_path);
  EXPECT_EQ(e.markers_matched, 6);
  EXPECT_EQ(e.markers_spurious, 1);
  EXPECT_EQ(e.markers_duplicated, 1);
  EXPECT_NEAR(e.marker_error_max_m, 0.03, 1e-9);
  EXPECT_NEAR(e.marker_error_rms_m, std::sqrt((0.03 * 0.03 + 0.02 * 0.02) / 6), 1e-9);
  EXPECT_NEAR(e.extent_true_m.x(), 2.0, 1e-12);
  EXPECT_NEAR(e.extent_true_m.y(), 1.2, 1e-12);
  EXPECT_NEAR(e.extent_m.x(), 2.0, 1e-9);
  EXPECT_NEAR(e.extent_m.y(), 1.2, 1e-9);
  EXPECT_NEAR(e.ate_m, 0.04, 1e-9);
  // Marker by marker: the matched ones in the map's order, the spurious one (key 15) left out.
  ASSERT_EQ(e.marker_errors.size(), 6u);
  EXPECT_EQ(e.marker_errors[1].key, 11);
  EXPECT_EQ(e.marker_errors[1].id, 1);
  EXPECT_NEAR((e.marker_errors[1].true_xy_m - Eigen::Vector2d(2.0, 0.3)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((e.marker_errors[1].error_xy_m - Eigen::Vector2d(0.0, 0.03)).norm(), 0.0, 1e-9);
  EXPECT_EQ(e.marker_errors[5].key, 16);
  EXPECT_NEAR(e.marker_errors[5].error_xy_m.norm(), 0.02, 1e-9);
  EXPECT_NEAR(e.marker_errors[0].error_xy_m.norm(), 0.0, 1e-9);
}

TEST(Evaluate, NamesTheMapsTurnAboutTheOrigin) {
  const std::vector<MarkerPose> truth = Arena();
  const Eigen::Isometry3d T_world_map = At(0.0, 0.6, M_PI / 2.0);
  // The map as built turned by half a degree about its origin marker (counterclockwise).
  const Eigen::Isometry3d turn = At(0.0, 0.0, 0.5 * M_PI / 180.0);
  std::vector<MarkerPose> map;
  for (const MarkerPose& m : truth) map.push_back({m.id, turn * T_world_map.inverse() * m.pose});
  const Evaluation e = Evaluate(map, {}, T_world_map, truth, {});
  EXPECT_NEAR(e.turn_about_origin_rad, 0.5 * M_PI / 180.0, 1e-9);
  EXPECT_GT(e.marker_error_max_m, 0.01) << "2 m from the origin, half a degree is 1.7 cm";
}

TEST(Evaluate, WorldFromMapAndOriginIdentification) {
  const std::vector<MarkerPose> truth = Arena();
  const Eigen::Isometry3d camera = At(0.5, 0.55, M_PI);
  const Eigen::Isometry3d seen = camera.inverse() * truth[0].pose;
  EXPECT_EQ(IdentifyOrigin(truth, 1, camera, seen, 0.2), 0u);
  EXPECT_FALSE(IdentifyOrigin(truth, 3, camera, seen, 0.2).has_value());
  const Eigen::Isometry3d anchor = At(0.0, 0.0, 0.3);
  EXPECT_TRUE((WorldFromMap(truth[0].pose, anchor) * anchor).isApprox(truth[0].pose));
}

TEST(Evaluate, InterpolatesHeadingTheShortWay) {
  const std::vector<StampedPose> path = {{0.0, {0.0, 0.0, 3.0}}, {1.0, {1.0, 0.0, -3.0}}};
  const geometry::Pose2 mid = Interpolate(path, 0.5);
  EXPECT_NEAR(mid.x, 0.5, 1e-12);
  EXPECT_NEAR(std::abs(mid.yaw), M_PI, 1e-9);
  EXPECT_NEAR(Interpolate(path, 5.0).x, 1.0, 1e-12);
}

}  // namespace
}  // namespace otslam::mission
