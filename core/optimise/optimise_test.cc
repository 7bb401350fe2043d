#include "core/optimise/optimise.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <sstream>

#include "core/map/map_file.h"
#include "core/map/map_picture.h"
#include "core/map/synthetic_scene.h"

namespace otslam::optimise {
namespace {

using map::SceneOptions;
using map::SyntheticScene;

struct PositionErrors {
  double rms = 0.0;
  double max = 0.0;
};

// Marker position errors (3D, metres) against the scene's truth in M; `true_marker_of` gives
// a node's index into scene.markers.
template <typename Pose, typename Truth>
PositionErrors ErrorsOf(const SyntheticScene& scene, const map::MarkerMap& map, Pose pose_of,
                        Truth true_marker_of) {
  PositionErrors e;
  int n = 0;
  for (const map::MarkerNode& node : map.Nodes()) {
    const Eigen::Isometry3d* pose = pose_of(node);
    if (!pose) continue;
    const Eigen::Vector3d truth = scene.markers[true_marker_of(node)].T_map_marker.translation();
    const double d = (pose->translation() - truth).norm();
    e.rms += d * d;
    e.max = std::max(e.max, d);
    ++n;
  }
  e.rms = n ? std::sqrt(e.rms / n) : 0.0;
  return e;
}

PositionErrors MapErrors(const SyntheticScene& scene, const map::MarkerMap& map) {
  return ErrorsOf(
      scene, map, [](const map::MarkerNode& n) { return &n.T_map_marker; },
      [&](const map::MarkerNode& n) { return map::TrueMarkerOf(scene, n); });
}

// `truth_of_photo`, when given, names the true marker of each node's first photo (maps built
// from photos of one detection each); otherwise the scene's own photos tell.
PositionErrors ResultErrors(const SyntheticScene& scene, const map::MarkerMap& map,
                            const OptimisedMap& result,
                            const std::map<int, int>* truth_of_photo = nullptr) {
  return ErrorsOf(
      scene, map,
      [&](const map::MarkerNode& n) -> const Eigen::Isometry3d* {
        const OptimisedMarker* m = result.Find(n.key);
        return m ? &m->T_map_marker : nullptr;
      },
      [&](const map::MarkerNode& n) {
        return truth_of_photo ? truth_of_photo->at(n.observations.front().photo)
                              : map::TrueMarkerOf(scene, n);
      });
}

TEST(Optimise, OptionsAreChecked) {
  std::string why;
  EXPECT_TRUE(JointOptions{}.IsValid(&why));
  EXPECT_TRUE(ThesisOptions{}.IsValid(&why));
  JointOptions joint;
  joint.max_ambiguity = 0.0;
  EXPECT_FALSE(joint.IsValid(&why));
  EXPECT_NE(why.find("max_ambiguity"), std::string::npos);
  joint = JointOptions{};
  joint.merge_within_sides = 1.0;
  EXPECT_FALSE(joint.IsValid(&why));
  EXPECT_NE(why.find("merge_within_sides"), std::string::npos);
  ThesisOptions thesis;
  thesis.max_iterations_per_view = 0;
  EXPECT_FALSE(thesis.IsValid(&why));
}

// Table 4.1's shape: a large initial RMS (the map's averaged poses through drifting robot
// poses) brought below 1 px by refining each view.
TEST(Optimise, ThesisMethodRefinesEveryViewBelowOnePixel) {
  const SyntheticScene scene = map::MakeScene(SceneOptions{});
  const map::MarkerMap map = map::BuildMap(scene);
  const OptimisedMap result = OptimiseThesis(map, scene.options.camera);
  const OptimisationSummary& s = result.summary;
  EXPECT_TRUE(s.converged) << s.termination;
  EXPECT_EQ(s.markers, static_cast<int>(map.Nodes().size()));
  EXPECT_GT(s.rms_initial_px, 3.0);
  EXPECT_LT(s.rms_final_px, 1.0);
  EXPECT_GT(s.iterations, s.observations);
  EXPECT_GT(s.max_sigma_thesis_x_m, 0.0);
  EXPECT_GT(s.max_sigma_thesis_z_m, 0.0);
  EXPECT_TRUE(result.markers.front().T_map_marker.isApprox(map.Origin().T_map_marker));
  // It only polishes the views: the map cannot get much better than the running means.
  const PositionErrors before = MapErrors(scene, map);
  const PositionErrors after = ResultErrors(scene, map, result);
  EXPECT_LT(after.rms, before.rms + 0.01);
}

TEST(Optimise, JointMeetsTheIssuesBarOnTheThesisArena) {
  for (unsigned seed : {1u, 2u, 3u}) {
    SceneOptions options;
    options.seed = seed;
    const SyntheticScene scene = map::MakeScene(options);
    const map::MarkerMap map = map::BuildMap(scene);
    const OptimisedMap result = OptimiseJoint(map, scene.options.camera);
    const OptimisationSummary& s = result.summary;
    EXPECT_TRUE(s.converged) << s.termination;
    EXPECT_TRUE(result.unplaced_keys.empty());
    EXPECT_LT(s.rms_final_px, 1.0) << "seed " << seed;
    EXPECT_GT(s.rms_initial_px, s.rms_final_px);
    const PositionErrors e = ResultErrors(scene, map, result);
    EXPECT_LE(e.rms, 0.02) << "seed " << seed;
    EXPECT_LE(e.max, 0.05) << "seed " << seed;
    // The gauge: the origin has not moved on the floor nor turned; its height is estimated.
    const Eigen::Isometry3d& origin = result.Find(0)->T_map_marker;
    EXPECT_TRUE(origin.linear().isApprox(map.Origin().T_map_marker.linear(), 1e-12));
    EXPECT_EQ(origin.translation().head<2>(), Eigen::Vector2d::Zero());
    EXPECT_NEAR(origin.translation().z(), scene.markers[0].T_map_marker.translation().z(), 0.005);
    EXPECT_EQ(result.Find(0)->sigma_xy_m, Eigen::Vector2d::Zero());
    for (const OptimisedMarker& m : result.markers) {
      EXPECT_TRUE(m.sigma_xy_m.allFinite()) << "node " << m.key;
      EXPECT_LT(m.sigma_xy_m.maxCoeff(), 0.05) << "node " << m.key;
    }
  }
}

// Drift and no reset at the origin: chaining error piles up round the loop, and the views of
// the origin at the end (associated through a wide gate) pull the whole map back.
TEST(Optimise, ReSeeingTheOriginClosesTheLoop) {
  SceneOptions options;
  options.drift_xy_m = 0.006;
  options.drift_yaw_rad = 0.012;
  options.reset_at_origin = false;
  options.map.association_gate_m = 0.3;  // so the drifting sightings still associate
  options.seed = 4;
  const SyntheticScene scene = map::MakeScene(options);
  const map::MarkerMap map = map::BuildMap(scene);
  const PositionErrors before = MapErrors(scene, map);
  EXPECT_GT(before.max, 0.08) << "the drift should be visible in the map as built";
  const OptimisedMap result = OptimiseJoint(map, scene.options.camera);
  const PositionErrors after = ResultErrors(scene, map, result);
  EXPECT_LT(result.summary.rms_final_px, 1.0);
  EXPECT_LE(after.rms, 0.02);
  EXPECT_LE(after.max, 0.05);
  EXPECT_GT(map.Origin().times_seen(), 1) << "the loop must end in view of the origin";
}

// The same drift behind the thesis's 10 cm gate: re-seen at the end of the loop, some markers
// became second nodes. The views that see both place them together, and the joint BA merges
// them into one marker each.
TEST(Optimise, JointMergesAMarkerMappedTwice) {
  SceneOptions options;
  options.drift_xy_m = 0.006;
  options.drift_yaw_rad = 0.012;
  options.reset_at_origin = false;
  options.seed = 4;
  const SyntheticScene scene = map::MakeScene(options);
  const map::MarkerMap map = map::BuildMap(scene);
  std::map<int, int> nodes_of_true;
  for (const map::MarkerNode& node : map.Nodes()) ++nodes_of_true[map::TrueMarkerOf(scene, node)];
  int twice = 0;
  for (const auto& [true_marker, nodes] : nodes_of_true) twice += nodes - 1;
  ASSERT_GT(twice, 0) << "the scene should map some marker twice";

  JointOptions keep_apart;
  keep_apart.merge_within_sides = 0.0;
  const OptimisedMap apart = OptimiseJoint(map, scene.options.camera, keep_apart);
  EXPECT_EQ(apart.markers.size(), map.Nodes().size());
  EXPECT_TRUE(apart.merged_keys.empty());

  const OptimisedMap merged = OptimiseJoint(map, scene.options.camera);
  EXPECT_EQ(merged.summary.merged_nodes, twice);
  ASSERT_EQ(merged.merged_keys.size(), static_cast<size_t>(twice));
  EXPECT_EQ(merged.markers.size(), nodes_of_true.size());
  EXPECT_TRUE(merged.unplaced_keys.empty());
  for (const auto& [kept, gone] : merged.merged_keys) {
    EXPECT_EQ(map::TrueMarkerOf(scene, *map.FindNode(kept)),
              map::TrueMarkerOf(scene, *map.FindNode(gone)))
        << "nodes " << kept << " and " << gone << " are two markers";
    EXPECT_EQ(merged.Find(gone), nullptr);
  }
  EXPECT_LT(merged.summary.rms_final_px, 1.0);
  const PositionErrors e = ResultErrors(scene, map, merged);
  EXPECT_LE(e.rms, 0.02);
  EXPECT_LE(e.max, 0.05);
}

TEST(Optimise, MarkersWithNoChainToTheOriginAreReportedNotPlaced) {
  const SyntheticScene scene = map::MakeScene(SceneOptions{});
  map::MarkerMap map = map::BuildMap(scene);
  // Two photos that see only one far marker (and nothing else): it is confirmed, but nothing
  // ties those photos to the rest, so its place in M is unknown to the joint problem.
  int number = map.Photos().back().number;
  const geometry::Pose2 robot{5.0, 5.0, 0.0};
  Eigen::Isometry3d far = map::MapFromOriginMarker(0.12);
  far.translation() = Eigen::Vector3d(5.8, 5.0, 0.12);
  for (int k = 0; k < 2; ++k) {
    map::PhotoRecord photo;
    photo.number = ++number;
    photo.robot = robot;
    markers::MarkerDetection d;
    d.id = 2;
    const Eigen::Isometry3d T_camera_marker =
        localise::CameraPose(robot, map.options().mount, 0.0).inverse() * far;
    d.T_camera_marker = T_camera_marker;
    const auto points = markers::MarkerFramePoints(2, map.options().marker_side_m);
    for (int j = 0; j < markers::kPointsPerMarker; ++j) {
      d.points[j] = scene.options.camera.Project(T_camera_marker * points[j]);
    }
    photo.detections.push_back(d);
    map.AddPhoto(photo);
  }
  const int far_key = map.Nodes().back().key;
  const OptimisedMap result = OptimiseJoint(map, scene.options.camera);
  ASSERT_EQ(result.unplaced_keys, std::vector<int>{far_key});
  EXPECT_EQ(result.Find(far_key), nullptr);
  EXPECT_EQ(static_cast<int>(result.markers.size()), static_cast<int>(map.Nodes().size()) - 1);
  EXPECT_LT(result.summary.rms_final_px, 1.0);
  EXPECT_EQ(result.robot.size(), map.Photos().size());
}

// The scene with every photo split into photos of one detection each, all of one stop: as in a
// run that pans the camera at a stop and sees a different marker in each photo.
// `truth_of_photo` gets each new photo's true marker (an index into scene.markers).
map::MarkerMap OneMarkerPerPhoto(const SyntheticScene& scene, bool stops_known,
                                 std::map<int, int>* truth_of_photo = nullptr) {
  map::MarkerMap map(scene.options.map);
  int number = 0;
  for (size_t p = 0; p < scene.photos.size(); ++p) {
    for (size_t k = 0; k < scene.photos[p].detections.size(); ++k) {
      const markers::MarkerDetection& d = scene.photos[p].detections[k];
      map::PhotoRecord photo = scene.photos[p];
      photo.number = ++number;
      photo.stop = stops_known ? static_cast<int>(p) : -1;
      photo.detections = {d};
      photo.detections[0].index_in_photo = 0;
      if (truth_of_photo) (*truth_of_photo)[photo.number] = scene.truth[p][k];
      if (map.HasOrigin()) {
        map.AddPhoto(photo);
      } else {
        map.AddFirstPhoto(photo, 0);
      }
    }
  }
  return map;
}

// Photos of one stop share one robot pose, which is what links the marker seen before a pan to
// the one seen after it: without the stops, no marker is tied to any other.
TEST(Optimise, PhotosOfOneStopShareTheRobotPose) {
  const SyntheticScene scene = map::MakeScene(SceneOptions{});
  const map::MarkerMap unknown = OneMarkerPerPhoto(scene, false);
  const OptimisedMap alone = OptimiseJoint(unknown, scene.options.camera);
  EXPECT_EQ(alone.summary.markers, 1) << "only the origin";
  std::map<int, int> truth_of_photo;
  const map::MarkerMap known = OneMarkerPerPhoto(scene, true, &truth_of_photo);
  const OptimisedMap result = OptimiseJoint(known, scene.options.camera);
  EXPECT_TRUE(result.unplaced_keys.empty());
  EXPECT_EQ(result.summary.markers, static_cast<int>(known.Nodes().size()));
  EXPECT_LT(result.summary.rms_final_px, 1.0);
  EXPECT_LE(ResultErrors(scene, known, result, &truth_of_photo).max, 0.05);
  for (size_t p = 1; p < known.Photos().size(); ++p) {
    if (known.Photos()[p].stop != known.Photos()[p - 1].stop) continue;
    EXPECT_EQ(result.robot[p].x, result.robot[p - 1].x) << "photo " << p;
    EXPECT_EQ(result.robot[p].yaw, result.robot[p - 1].yaw) << "photo " << p;
  }
}

// The scene's stops, each photographing its markers one at a time with the camera panned to
// centre it (as the explorer verifies a marker); the servo misses each commanded pan by
// `pan_sd_rad`, and the photos record the commanded pan only.
map::MarkerMap OnePanPerMarker(const SyntheticScene& scene, double pan_sd_rad,
                               std::map<int, int>* truth_of_photo) {
  map::MarkerMap map(scene.options.map);
  const map::MapOptions& mo = scene.options.map;
  std::mt19937 rng(7);
  std::normal_distribution<double> unit(0.0, 1.0);
  int number = 0;
  for (size_t p = 0; p < scene.photos.size(); ++p) {
    for (int m : scene.truth[p]) {
      const Eigen::Isometry3d& T_map_marker = scene.markers[m].T_map_marker;
      const Eigen::Vector3d in_base =
          scene.true_robot[p].ToIsometry3().inverse() * T_map_marker.translation();
      map::PhotoRecord photo = scene.photos[p];
      photo.number = ++number;
      photo.stop = static_cast<int>(p);
      photo.pan_rad = std::atan2(in_base.y(), in_base.x() - mo.mount.pan_axis_forward_m);
      const double true_pan = photo.pan_rad + pan_sd_rad * unit(rng);
      markers::MarkerDetection d;
      d.id = scene.markers[m].id;
      d.T_camera_marker =
          localise::CameraPose(scene.true_robot[p], mo.mount, true_pan).inverse() * T_map_marker;
      const auto points = markers::MarkerFramePoints(d.id, mo.marker_side_m);
      for (int j = 0; j < markers::kPointsPerMarker; ++j) {
        d.points[j] = scene.options.camera.Project(d.T_camera_marker * points[j]) +
                      scene.options.pixel_noise_px * Eigen::Vector2d(unit(rng), unit(rng));
      }
      photo.detections = {d};
      (*truth_of_photo)[photo.number] = m;
      if (map.HasOrigin()) {
        map.AddPhoto(photo);
      } else {
        map.AddFirstPhoto(photo, 0);
      }
    }
  }
  return map;
}

// A servo that misses the commanded pan by a degree or two: the joint BA estimates each photo's
// pan; holding the pans as commanded leaves pixels unexplained and the markers further off.
TEST(Optimise, JointEstimatesThePanTheServoMissed) {
  const SyntheticScene scene = map::MakeScene(SceneOptions{});
  std::map<int, int> truth_of_photo;
  const map::MarkerMap map = OnePanPerMarker(scene, 1.5 * M_PI / 180.0, &truth_of_photo);
  // Every view kept: held pans leave pixels that the outlier test would otherwise take away.
  JointOptions estimate;
  estimate.outlier_rounds = 0;
  JointOptions held = estimate;
  held.pan_sd_rad = 0.0;
  const OptimisedMap as_commanded = OptimiseJoint(map, scene.options.camera, held);
  const OptimisedMap estimated = OptimiseJoint(map, scene.options.camera, estimate);
  EXPECT_TRUE(estimated.summary.converged) << estimated.summary.termination;
  EXPECT_LT(estimated.summary.rms_final_px, 1.0);
  EXPECT_GT(as_commanded.summary.rms_final_px, 2.0 * estimated.summary.rms_final_px);
  EXPECT_EQ(estimated.summary.markers, static_cast<int>(map.Nodes().size()));
  const PositionErrors e = ResultErrors(scene, map, estimated, &truth_of_photo);
  // Measured: 0.65 against 3.5 px, 4.7 against 8.6 cm (one marker per photo constrains the
  // map much less than the scene's photos do).
  EXPECT_LT(e.rms, 0.7 * ResultErrors(scene, map, as_commanded, &truth_of_photo).rms);
}

// One view with a point 30 px off (a bad detection, in a photo that sees two markers): the
// joint BA leaves it out after the first solution and places the markers as without it.
TEST(Optimise, JointLeavesOutAViewItCannotExplain) {
  map::SyntheticScene scene = map::MakeScene(SceneOptions{});
  const map::MarkerMap clean = map::BuildMap(scene);
  size_t photo = scene.photos.size() / 2;
  while (scene.photos[photo].detections.size() < 2) ++photo;
  scene.photos[photo].detections.front().points[0].x() += 30.0;
  const map::MarkerMap map = map::BuildMap(scene);
  JointOptions options;
  options.max_ambiguity = 1.0;  // as `otslam run` does: the spoilt view is a near-frontal one
  JointOptions keep_all = options;
  keep_all.outlier_rounds = 0;
  const OptimisedMap kept = OptimiseJoint(map, scene.options.camera, keep_all);
  const OptimisedMap result = OptimiseJoint(map, scene.options.camera, options);
  EXPECT_EQ(kept.summary.dropped_outliers, 0);
  EXPECT_EQ(result.summary.dropped_outliers, 1);
  EXPECT_EQ(result.summary.observations, kept.summary.observations - 1);
  EXPECT_LT(result.summary.rms_final_px, 1.0);
  EXPECT_GT(kept.summary.rms_final_px, 1.0);
  const double without =
      ResultErrors(scene, clean, OptimiseJoint(clean, scene.options.camera, options)).rms;
  EXPECT_NEAR(ResultErrors(scene, map, result).rms, without, 0.002);
  EXPECT_GT(ResultErrors(scene, map, kept).rms, ResultErrors(scene, map, result).rms);
}

// Every view of the origin spoilt: once they are left out nothing is tied to the origin, and the
// result places nothing and says why (it once handed Ceres a gauge for a block it never had).
TEST(Optimise, JointPlacesNothingWhenTheOriginsViewsAreLeftOut) {
  map::SyntheticScene scene = map::MakeScene(SceneOptions{});
  const map::MarkerMap clean = map::BuildMap(scene);
  ASSERT_GE(clean.Origin().times_seen(), 2);
  for (const map::Observation& o : clean.Origin().observations) {
    scene.photos[o.photo - 1].detections[o.detection].points[0].x() += 40.0;
  }
  const map::MarkerMap map = map::BuildMap(scene);
  JointOptions options;
  options.max_ambiguity = 1.0;
  const OptimisedMap result = OptimiseJoint(map, scene.options.camera, options);
  EXPECT_TRUE(result.markers.empty());
  EXPECT_EQ(result.unplaced_keys.size(), map.Nodes().size());
  EXPECT_GE(result.summary.dropped_outliers, clean.Origin().times_seen());
  EXPECT_NE(result.summary.termination.find("origin"), std::string::npos)
      << result.summary.termination;
}

TEST(Optimise, EmptyMapsGiveEmptyResults) {
  const camera::CameraModel camera = camera::ThesisCamera();
  const map::MarkerMap empty{map::MapOptions{}};
  for (const OptimisedMap& r : {OptimiseJoint(empty, camera), OptimiseThesis(empty, camera)}) {
    EXPECT_TRUE(r.markers.empty());
    EXPECT_EQ(r.summary.observations, 0);
    EXPECT_NE(r.summary.termination.find("nothing to optimise"), std::string::npos);
  }
}

TEST(Optimise, AmbiguousViewsAreLeftOut) {
  SceneOptions options;
  SyntheticScene scene = map::MakeScene(options);
  int marked = 0;
  for (size_t k = 1; k < scene.photos.size(); k += 3) {
    for (auto& d : scene.photos[k].detections) {
      d.ambiguity = 0.99;
      ++marked;
    }
  }
  const map::MarkerMap map = map::BuildMap(scene);
  const OptimisedMap result = OptimiseJoint(map, scene.options.camera);
  EXPECT_GT(result.summary.dropped_ambiguous, 0);
  EXPECT_LE(result.summary.dropped_ambiguous, marked);
  JointOptions keep_all;
  keep_all.max_ambiguity = 1.0;
  EXPECT_EQ(OptimiseJoint(map, scene.options.camera, keep_all).summary.dropped_ambiguous, 0);
}

// Real maps of scenarios/l-room-loop.yaml, built by the whole pipeline in the simulator
// (tests/data/optimise/l-room-seed*), with the true markers in their frame.
struct FloorErrors {
  double rms = 0.0, max = 0.0;
  int unmatched = 0;  // markers with no true one of their ID within 0.3 m
};

using FloorMarkers = std::vector<std::pair<int, Eigen::Vector2d>>;

FloorErrors AgainstTruth(const FloorMarkers& truth, const FloorMarkers& placed) {
  FloorErrors e;
  int n = 0;
  for (const auto& [id, xy] : placed) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& [true_id, true_xy] : truth) {
      if (true_id == id) nearest = std::min(nearest, (xy - true_xy).norm());
    }
    if (nearest > 0.3) {
      ++e.unmatched;
      continue;
    }
    e.rms += nearest * nearest;
    e.max = std::max(e.max, nearest);
    ++n;
  }
  e.rms = n ? std::sqrt(e.rms / n) : 0.0;
  return e;
}

const std::filesystem::path kLRoomData =
    std::filesystem::path(OTSLAM_SOURCE_DIR) / "tests/data/optimise";

FloorMarkers LRoomTruth() {
  FloorMarkers truth;
  std::ifstream in(kLRoomData / "l-room-true-markers.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    int id = 0;
    Eigen::Vector2d xy;
    fields >> id >> xy.x() >> xy.y();
    truth.emplace_back(id, xy);
  }
  return truth;
}

FloorMarkers FloorOf(const std::vector<map::MapMarker>& markers) {
  FloorMarkers out;
  for (const map::MapMarker& m : markers) {
    out.emplace_back(m.id, m.T_map_marker.translation().head<2>());
  }
  return out;
}

// Seed 9: its loop re-sees the origin only from 3.6 m away and nothing else links the first
// stops to the rest, so the views alone barely fix the map's turn about the origin: solved alone
// they turned it 7 degrees (16 cm RMS against 2.4 cm as built). The robot's motion between stops,
// added because the views leave markers uncertain by more than 10 cm, holds it.
TEST(Optimise, JointHoldsTheTurnOfAMapLinkedOnlyByFarViews) {
  const map::MarkerMap map = map::LoadMap(kLRoomData / "l-room-seed9/map.json");
  const FloorMarkers truth = LRoomTruth();
  ASSERT_EQ(truth.size(), 27u);  // worlds/l-room.yaml: 19 wall markers, 8 on the boxes
  const camera::CameraModel camera = camera::ThesisCamera();
  JointOptions options;
  options.max_ambiguity = 1.0;  // as `otslam run` does
  JointOptions views_only = options;
  views_only.odometry_sd_m = 0.0;
  const OptimisedMap alone = OptimiseJoint(map, camera, views_only);
  const OptimisedMap result = OptimiseJoint(map, camera, options);
  const FloorErrors built = AgainstTruth(truth, FloorOf(map::MapMarkers(map)));
  const FloorErrors turned = AgainstTruth(truth, FloorOf(alone.AsMapMarkers()));
  const FloorErrors held = AgainstTruth(truth, FloorOf(result.AsMapMarkers()));
  // Measured: as built 2.4 / 4.8 cm; views alone 16.2 / 28.3 cm (5 markers beyond 0.3 m) and a
  // largest sigma of 23 cm; held 1.6 / 3.2 cm.
  EXPECT_EQ(built.unmatched, 0);
  EXPECT_GT(turned.unmatched + (turned.rms > 0.1), 0) << "the views alone no longer turn it";
  EXPECT_GT(std::max(alone.summary.max_sigma_thesis_x_m, alone.summary.max_sigma_thesis_z_m), 0.1);
  EXPECT_EQ(held.unmatched, 0);
  EXPECT_LE(held.rms, 0.02);
  EXPECT_LE(held.max, 0.05);
  EXPECT_LE(held.rms, built.rms);
  EXPECT_LE(held.max, built.max);
  EXPECT_LT(result.summary.rms_final_px, 1.0);
  EXPECT_EQ(result.summary.markers, static_cast<int>(map.Nodes().size()));
}

// Seed 10 (session 11's final tree): near the end of its loop, the map's estimate 45 cm and 12
// degrees off, the robot saw the origin from 3.5-3.6 m, face on (ambiguity 0.5-0.95), and the
// map took it for node 4, the wall marker 42 cm from it across the corner; the box marker node 1,
// seen again from 1.3-1.8 m, closes the loop. The first solution, held open by node 4's wrong
// views, explained neither those (3-4 px) nor node 1's first, clear views (9-10 px); leaving out
// every view over 3 px at once took node 1's first views away, then the origin's nearest view,
// and the rest of the map came out a quarter turn about the east corner (21 of its 24 markers
// more than 30 cm from every true marker of their ID). The ambiguous views left out first, the
// clear ones agree with the rest.
TEST(Optimise, JointLeavesOutAmbiguousViewsBeforeTheClearOnesTheyContradict) {
  const map::MarkerMap map = map::LoadMap(kLRoomData / "l-room-seed10/map.json");
  const FloorMarkers truth = LRoomTruth();
  const camera::CameraModel camera = camera::ThesisCamera();
  JointOptions options;
  options.max_ambiguity = 1.0;  // as `otslam run` does
  JointOptions all_at_once = options;
  all_at_once.outlier_ambiguous_above = 1.0;
  const OptimisedMap turned = OptimiseJoint(map, camera, all_at_once);
  const OptimisedMap result = OptimiseJoint(map, camera, options);
  const FloorErrors at_once = AgainstTruth(truth, FloorOf(turned.AsMapMarkers()));
  const FloorErrors first = AgainstTruth(truth, FloorOf(result.AsMapMarkers()));
  // Measured: as built 16.4 / 28.6 cm (9 markers beyond 0.3 m); all at once 21 beyond 0.3 m
  // (the 3 left within 0.1 cm); ambiguous first 0.2 / 0.4 cm, 16 views left out, 6 nodes merged.
  EXPECT_GT(at_once.unmatched, 10) << "all at once no longer turns it";
  EXPECT_EQ(first.unmatched, 0);
  EXPECT_LE(first.rms, 0.02);
  EXPECT_LE(first.max, 0.05);
  EXPECT_LT(result.summary.rms_final_px, 1.0);
  EXPECT_GT(result.summary.dropped_outliers, 0);
}

// Where the views pin every marker (the thesis arena), the robot's motion is left out: the result
// is the views' alone, to the last bit.
TEST(Optimise, JointLeavesTheOdometryOutWhereTheViewsSuffice) {
  const SyntheticScene scene = map::MakeScene(SceneOptions{});
  const map::MarkerMap map = map::BuildMap(scene);
  JointOptions views_only;
  views_only.odometry_sd_m = 0.0;
  const OptimisedMap alone = OptimiseJoint(map, scene.options.camera, views_only);
  const OptimisedMap result = OptimiseJoint(map, scene.options.camera);
  ASSERT_EQ(result.markers.size(), alone.markers.size());
  EXPECT_EQ(result.summary.iterations, alone.summary.iterations);
  for (size_t i = 0; i < result.markers.size(); ++i) {
    EXPECT_EQ(result.markers[i].T_map_marker.translation(),
              alone.markers[i].T_map_marker.translation());
  }
}

}  // namespace
}  // namespace otslam::optimise
