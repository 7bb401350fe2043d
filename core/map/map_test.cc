#include "core/map/map.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "core/map/synthetic_scene.h"

namespace otslam::map {
namespace {

// A detection of a marker placed at `T_map_marker`, seen from `robot` with pan 0.
markers::MarkerDetection SeenFrom(const MapOptions& options, const geometry::Pose2& robot,
                                  const Eigen::Isometry3d& T_map_marker, int id) {
  markers::MarkerDetection d;
  d.id = id;
  d.T_camera_marker = localise::CameraPose(robot, options.mount, 0.0).inverse() * T_map_marker;
  return d;
}

Eigen::Isometry3d Shifted(const Eigen::Isometry3d& pose, double dx, double dy) {
  Eigen::Isometry3d out = pose;
  out.translation() += Eigen::Vector3d(dx, dy, 0.0);
  return out;
}

// Starts `map` at the origin marker with the robot 0.8 m in front of it, seeing it and `more`.
void StartAtOrigin(MarkerMap& map, const MapOptions& options,
                   std::vector<markers::MarkerDetection> more = {}) {
  PhotoRecord photo;
  photo.number = 1;
  photo.detections.push_back(
      SeenFrom(options, {0.8, 0.0, M_PI}, MapFromOriginMarker(options.mount.height_m), 1));
  for (auto& d : more) photo.detections.push_back(d);
  map.AddFirstPhoto(photo, 0);
}

class MapByHand : public ::testing::Test {
 protected:
  // Starts a map at the origin with the robot 0.8 m in front of it, and returns the robot pose.
  geometry::Pose2 Start(std::vector<markers::MarkerDetection> more = {}) {
    StartAtOrigin(map, options, std::move(more));
    return map.Photos().front().robot;
  }
  std::vector<Association> Add(int number, const geometry::Pose2& robot,
                               std::vector<markers::MarkerDetection> detections) {
    PhotoRecord photo;
    photo.number = number;
    photo.robot = robot;
    photo.detections = std::move(detections);
    return map.AddPhoto(photo);
  }

  MapOptions options;
  MarkerMap map{options};
  Eigen::Isometry3d origin = MapFromOriginMarker(options.mount.height_m);
  // A wall marker 0.5 m to the right of the origin on the same wall.
  Eigen::Isometry3d second = Shifted(origin, 0.0, 0.5);
};

TEST_F(MapByHand, FirstPhotoPlacesTheRobotFromTheOrigin) {
  const geometry::Pose2 robot = Start();
  EXPECT_NEAR(robot.x, 0.8, 1e-9);
  EXPECT_NEAR(robot.y, 0.0, 1e-9);
  EXPECT_NEAR(std::abs(robot.yaw), M_PI, 1e-9);
  ASSERT_EQ(map.Nodes().size(), 1u);
  EXPECT_EQ(map.Origin().key, 0);
  EXPECT_TRUE(map.Origin().T_map_marker.isApprox(origin, 1e-12));
  EXPECT_NEAR(map.origin_height_m(), options.mount.height_m, 1e-12);
}

TEST_F(MapByHand, ConfirmsOnTheSecondSightingAndNeverBefore) {
  const geometry::Pose2 robot = Start({SeenFrom(options, {0.8, 0.0, M_PI}, second, 1)});
  EXPECT_EQ(map.Nodes().size(), 1u);
  ASSERT_EQ(map.Candidates().size(), 1u);
  const int key = map.Candidates().front().key;
  EXPECT_EQ(map.FindNode(key), nullptr);
  EXPECT_EQ(map.NearestNode(1, second.translation().head<2>(), 0.1), nullptr);

  // Seen again 4 cm off (within the 10 cm gate): confirmed, at the mean of the two sightings.
  const auto result = Add(2, robot, {SeenFrom(options, robot, Shifted(second, 0.04, 0.0), 1)});
  ASSERT_EQ(result.size(), 1u);
  EXPECT_EQ(result[0].kind, Association::Kind::kConfirmed);
  EXPECT_EQ(result[0].key, key);
  ASSERT_NE(map.FindNode(key), nullptr);
  EXPECT_TRUE(map.Candidates().empty());
  const MarkerNode& node = *map.FindNode(key);
  EXPECT_EQ(node.times_seen(), 2);
  EXPECT_NEAR(node.xy().x(), 0.02, 1e-9);
  EXPECT_NEAR(node.xy().y(), 0.5, 1e-9);
  EXPECT_NEAR(node.sum_xy.x(), 0.04, 1e-9);
  EXPECT_EQ(map.NearestNode(1, {0.0, 0.5}, 0.1), &node);
}

TEST_F(MapByHand, OutsideTheGateIsAnotherMarkerAndOtherIdsNeverMatch) {
  const geometry::Pose2 robot = Start({SeenFrom(options, {0.8, 0.0, M_PI}, second, 1)});
  const auto result = Add(2, robot,
                          {SeenFrom(options, robot, Shifted(second, 0.0, 0.12), 1),
                           SeenFrom(options, robot, second, 2)});
  EXPECT_EQ(result[0].kind, Association::Kind::kCandidate);
  EXPECT_EQ(result[1].kind, Association::Kind::kCandidate);
  EXPECT_EQ(map.Candidates().size(), 3u);
  EXPECT_EQ(map.Nodes().size(), 1u);
}

TEST_F(MapByHand, OriginStaysFixedAndUnknownIdsAreLoggedOnly) {
  const geometry::Pose2 robot = Start();
  markers::MarkerDetection unknown = SeenFrom(options, robot, second, markers::kUnknownMarkerId);
  const auto result =
      Add(2, robot, {SeenFrom(options, robot, Shifted(origin, 0.03, 0.03), 1), unknown});
  EXPECT_EQ(result[0].kind, Association::Kind::kMatched);
  EXPECT_EQ(result[0].key, 0);
  EXPECT_EQ(result[1].kind, Association::Kind::kUnknownId);
  EXPECT_TRUE(map.Origin().T_map_marker.isApprox(origin, 1e-12));
  EXPECT_EQ(map.Origin().times_seen(), 2);
  EXPECT_EQ(map.Photos().back().detections.size(), 2u);
}

TEST_F(MapByHand, TwoDetectionsInOnePhotoCannotShareANode) {
  const geometry::Pose2 robot = Start();
  const auto result = Add(2, robot,
                          {SeenFrom(options, robot, Shifted(origin, 0.01, 0.0), 1),
                           SeenFrom(options, robot, Shifted(origin, 0.0, 0.02), 1)});
  EXPECT_EQ(result[0].kind, Association::Kind::kMatched);
  EXPECT_EQ(result[1].kind, Association::Kind::kDuplicate);
  EXPECT_EQ(map.Origin().times_seen(), 2);
}

TEST(MapGate, GrowsWithTheSightingsRange) {
  MapOptions options;
  options.association_gate_per_m2 = 0.005;  // 10 cm + 0.5 cm per m^2: about 16 cm at 3.4 m
  MarkerMap map(options);
  StartAtOrigin(map, options);
  const Eigen::Isometry3d origin = MapFromOriginMarker(options.mount.height_m);
  const auto sighting = [&](int number, double range_m) {
    PhotoRecord photo;
    photo.number = number;
    photo.robot = {range_m, 0.0, M_PI};
    photo.detections.push_back(SeenFrom(options, photo.robot, Shifted(origin, 0.0, 0.14), 1));
    return map.AddPhoto(photo).front().kind;
  };
  // 14 cm off: the origin from 3.5 m, another marker from 0.8 m.
  EXPECT_EQ(sighting(2, 3.5), Association::Kind::kMatched);
  EXPECT_EQ(sighting(3, 0.8), Association::Kind::kCandidate);
  options.association_gate_per_m2 = -0.001;
  EXPECT_FALSE(options.IsValid(nullptr));
}

// Seed 8 of scenarios/l-room-loop.yaml (session 12's final tree, map.json): at the end of the
// loop the robot, its estimate drifted, saw the origin from 3.62 m 18.3 cm from its node
// (photo 108: 7.6 cm along the wall, 16.7 cm out of it), beyond the 16.6 cm gate; seen again
// from 3.48 m it became a second node of the origin, 9 cm from it after the joint BA.
TEST(MapGate, ASightingJustBeyondANodesGateIsNoNewMarker) {
  for (const double min_gates : {1.0, 2.0}) {
    SCOPED_TRACE(min_gates);
    MapOptions options;
    options.association_gate_per_m2 = 0.005;
    options.new_marker_min_gates = min_gates;
    MarkerMap map(options);
    StartAtOrigin(map, options);
    const Eigen::Isometry3d origin = MapFromOriginMarker(options.mount.height_m);
    const auto sighting = [&](int number, double dx, double dy) {
      PhotoRecord photo;
      photo.number = number;
      photo.robot = {3.6, 0.0, M_PI};
      photo.detections.push_back(SeenFrom(options, photo.robot, Shifted(origin, dx, dy), 1));
      return map.AddPhoto(photo).front().kind;
    };
    EXPECT_EQ(sighting(2, 0.076, 0.167),
              min_gates > 1.0 ? Association::Kind::kNearNode : Association::Kind::kCandidate);
    // P4, 0.42 m from the origin across the corner, is another marker.
    EXPECT_EQ(sighting(3, 0.30, -0.30), Association::Kind::kCandidate);
  }
  MapOptions options;
  options.new_marker_min_gates = 0.5;
  EXPECT_FALSE(options.IsValid(nullptr));
}

TEST(MapSynthetic, ThesisArenaMapsEveryMarkerSeenTwiceOnce) {
  const SyntheticScene scene = MakeScene(SceneOptions{});
  const MarkerMap map = BuildMap(scene);
  std::vector<int> sightings(scene.markers.size(), 0);
  for (const auto& seen : scene.truth) {
    for (int m : seen) ++sightings[m];
  }
  std::set<int> mapped;
  for (const MarkerNode& node : map.Nodes()) {
    const int truth = TrueMarkerOf(scene, node);
    EXPECT_TRUE(mapped.insert(truth).second) << "true marker " << truth << " mapped twice";
    EXPECT_EQ(node.id, scene.markers[truth].id);
    const double error =
        (node.T_map_marker.translation() - scene.markers[truth].T_map_marker.translation())
            .head<2>()
            .norm();
    EXPECT_LT(error, 0.10) << "node " << node.key;
  }
  int expected = 0;
  for (int n : sightings) expected += n >= 2;
  EXPECT_EQ(static_cast<int>(mapped.size()), expected);
  EXPECT_GE(expected, 10);
}

// The grid must answer exactly what a scan over every node answers, on a large map.
TEST(MapSynthetic, GridLookupAgreesWithAScanOnALargeMap) {
  SceneOptions options;
  options.arena_m = {6.0, 4.0};
  options.wall_marker_spacing_m = 0.3;
  options.boxes = false;
  options.photos = 120;
  options.path_offset_m = 0.6;
  options.drift_xy_m = 0.0;
  options.drift_yaw_rad = 0.0;
  const MarkerMap map = BuildMap(MakeScene(options));
  ASSERT_GT(map.Nodes().size(), 40u);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-1.0, 5.0), y(-4.0, 4.0);
  std::uniform_real_distribution<double> reach(0.02, 0.4);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d q{x(rng), y(rng)};  // braces: drawn left to right on every compiler
    const double r = reach(rng);
    const MarkerNode* best = nullptr;
    for (const MarkerNode& n : map.Nodes()) {
      const double d = (n.xy() - q).norm();
      if (n.id == 1 && d < r && (!best || d < (best->xy() - q).norm())) best = &n;
    }
    EXPECT_EQ(map.NearestNode(1, q, r), best) << "query " << q.transpose() << " r " << r;
  }
}

}  // namespace
}  // namespace otslam::map
