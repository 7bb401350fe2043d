// Relocalisation on exact and noisy constellations made from the thesis arena's markers (the
// rendered and detected version is tests/navigate/relocalise_render_test.cc).
#include "core/navigate/relocalise.h"

#include <gtest/gtest.h>

#include <random>

#include "core/navigate/test_arena.h"

namespace otslam::navigate {
namespace {

localise::CameraMount Mount() {
  localise::CameraMount mount;
  mount.forward_m = mount.pan_axis_forward_m = 0.06;
  mount.height_m = 0.13;
  return mount;
}

// What the camera at `pose` and `pan` sees of `markers`: in view, 0.3..1.5 m, face turned
// toward the camera within 60 degrees (no occlusion: the tests pick clear views).
std::vector<SeenMarker> See(const geometry::Pose2& pose, double pan,
                            const std::vector<MapMarkerPose>& markers, std::mt19937* noise_rng,
                            double noise_m) {
  const camera::CameraModel camera = camera::ThesisCamera();
  const Eigen::Isometry3d T_map_camera = localise::CameraPose(pose, Mount(), pan);
  const Eigen::Isometry3d T_base_camera = localise::BaseFromCamera(Mount(), pan);
  std::normal_distribution<double> noise(0.0, noise_m);
  std::vector<SeenMarker> seen;
  for (const MapMarkerPose& m : markers) {
    const Eigen::Isometry3d T_camera_marker = T_map_camera.inverse() * m.T_map_marker;
    const Eigen::Vector3d t = T_camera_marker.translation();
    if (t.z() <= 0.0 || t.norm() < 0.3 || t.norm() > 1.5) continue;
    const Eigen::Vector3d out = -T_camera_marker.linear().col(2);
    if (out.dot(-t.normalized()) < std::cos(60.0 * M_PI / 180.0)) continue;
    const Eigen::Vector2d px = camera.Project(t);
    if (px.x() < 20 || px.y() < 20 || px.x() > camera.width - 21 || px.y() > camera.height - 21)
      continue;
    Eigen::Isometry3d T_base_marker = T_base_camera * T_camera_marker;
    if (noise_rng) {
      T_base_marker.translation() += Eigen::Vector3d(noise(*noise_rng), noise(*noise_rng), 0.0);
    }
    seen.push_back({m.id, 1, pan, t.norm(), T_base_marker});
  }
  return seen;
}

ViewModel View(std::vector<double> pans) {
  ViewModel view;
  view.mount = Mount();
  view.pans_rad = std::move(pans);
  return view;
}

std::vector<double> SweepPans() {
  std::vector<double> pans;
  for (int deg = -90; deg <= 90; deg += 30) pans.push_back(deg * M_PI / 180.0);
  return pans;
}

bool Near(const geometry::Pose2& a, const geometry::Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) < 0.05 &&
         std::abs(geometry::WrapAngle(a.yaw - b.yaw)) < 5.0 * M_PI / 180.0;
}

TEST(Relocalise, TwoWallMarkersOfASymmetricRoomAreAmbiguous) {
  // Facing the east wall from the middle: P3 and P4 look exactly as P9 and P8 do from the
  // point reflected through the room's centre, facing west.
  const std::vector<MapMarkerPose> arena = testing::ThesisArena();
  const geometry::Pose2 truth{1.45, 0.6, 0.0};
  std::vector<SeenMarker> seen;
  for (int key : {3, 4}) {
    const Eigen::Isometry3d T_base_marker = truth.ToIsometry3().inverse() * arena[key].T_map_marker;
    seen.push_back({1, 1, 0.0, T_base_marker.translation().norm(), T_base_marker});
  }
  const Relocalisation r = Relocalise(seen, arena, LayoutFromMarkers(arena, LayoutOptions{}),
                                      View({0.0}), RelocaliseOptions{});
  EXPECT_EQ(r.verdict, Relocalisation::Verdict::kAmbiguous) << r.why;
  EXPECT_EQ(r.chosen(), nullptr);
  ASSERT_GE(r.candidates.size(), 2u);
  const geometry::Pose2 mirrored{0.55, 0.6, M_PI};
  EXPECT_TRUE((Near(r.candidates[0].pose, truth) && Near(r.candidates[1].pose, mirrored)) ||
              (Near(r.candidates[1].pose, truth) && Near(r.candidates[0].pose, mirrored)))
      << r.why;
  EXPECT_NE(r.why.find("ambiguous"), std::string::npos);
}

TEST(Relocalise, ABoxMarkerOutweighsAWallMarker) {
  // A map made by exploring, lacking P3 (key 3) though it has its half-turn twin P8 (key 8).
  // From the south-west corner facing east the robot sees P1, P2, P3 and the east box's ID 2.
  // The truth explains P1, P2 and ID 2; the twin pose (1.65, 0.9, facing west) explains the
  // three wall markers as P6, P7, P8. One box marker of its ID says more than one wall marker of
  // the seven: the truth wins by a clear margin.
  const std::vector<MapMarkerPose> arena = testing::ThesisArena();
  std::vector<MapMarkerPose> map;
  for (int key : {1, 2, 6, 7, 8, 10}) map.push_back(arena[key]);
  const geometry::Pose2 truth{0.35, 0.30, 0.0};
  std::vector<SeenMarker> seen;
  for (int key : {1, 2, 3, 10}) {
    const Eigen::Isometry3d T_base_marker = truth.ToIsometry3().inverse() * arena[key].T_map_marker;
    seen.push_back({arena[key].id, 1, 0.0, T_base_marker.translation().norm(), T_base_marker});
  }
  const Relocalisation r = Relocalise(seen, map, LayoutFromMarkers(map, LayoutOptions{}),
                                      View({0.0}), RelocaliseOptions{});
  ASSERT_EQ(r.verdict, Relocalisation::Verdict::kLocalised) << r.why;
  EXPECT_TRUE(Near(r.chosen()->pose, truth)) << r.why;
  EXPECT_EQ(r.chosen()->matched, 3);
}

TEST(Relocalise, OneWallMarkerIsNoMatch) {
  const std::vector<MapMarkerPose> arena = testing::ThesisArena();
  const geometry::Pose2 truth{1.0, 0.45, -M_PI / 2};
  const std::vector<SeenMarker> seen = See(truth, 0.0, arena, nullptr, 0.0);
  ASSERT_EQ(seen.size(), 1u);
  const Relocalisation r = Relocalise(seen, arena, LayoutFromMarkers(arena, LayoutOptions{}),
                                      View({0.0}), RelocaliseOptions{});
  EXPECT_EQ(r.verdict, Relocalisation::Verdict::kNoMatch) << r.why;
}

TEST(Relocalise, PanSweepsFindTheTruthFromRandomPoses) {
  // The arena is symmetric under a half turn about its centre except for the box markers, so a
  // sweep that sees only wall markers is ambiguous; a second sweep after turning in place (as
  // RelocaliseByLooking does) sees the rest of the room.
  const std::vector<MapMarkerPose> arena = testing::ThesisArena();
  const Layout layout = LayoutFromMarkers(arena, LayoutOptions{});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0.25, 1.75), y(0.25, 0.95), yaw(-M_PI, M_PI);
  int trials = 0, localised = 0, first_sweep = 0;
  while (trials < 20) {
    const geometry::Pose2 at{x(rng), y(rng), yaw(rng)};
    if (std::abs(at.y - 0.6) < 0.25 && (std::abs(at.x - 0.7) < 0.25 || std::abs(at.x - 1.3) < 0.25))
      continue;  // inside or touching a box
    ++trials;
    for (int stop = 0; stop < 2; ++stop) {
      const geometry::Pose2 truth{at.x, at.y, geometry::WrapAngle(at.yaw + stop * M_PI)};
      std::vector<SeenMarker> seen;
      for (double pan : SweepPans()) {
        const std::vector<SeenMarker> more = See(truth, pan, arena, &rng, 0.01);
        seen.insert(seen.end(), more.begin(), more.end());
      }
      const Relocalisation r =
          Relocalise(seen, arena, layout, View(SweepPans()), RelocaliseOptions{});
      if (r.verdict == Relocalisation::Verdict::kAmbiguous) {
        // Refused, but the truth must be among the answers it could not tell apart.
        ASSERT_GE(r.candidates.size(), 2u);
        EXPECT_TRUE(Near(r.candidates[0].pose, truth) || Near(r.candidates[1].pose, truth))
            << r.why;
        continue;
      }
      ASSERT_NE(r.chosen(), nullptr) << r.why;
      EXPECT_TRUE(Near(r.chosen()->pose, truth)) << "confidently wrong: " << r.why;
      EXPECT_LT(r.chosen()->residual_m, 0.03);
      ++localised;
      first_sweep += stop == 0;
      break;
    }
  }
  // What is left ambiguous is the middle of the room, between the boxes, where the box markers
  // are too close or edge-on: measured 16 of 20, the four refusals all in the gap between the
  // boxes.
  EXPECT_GE(localised, 16);
  EXPECT_LT(first_sweep, localised);  // the half turn was needed at least once
}

TEST(Relocalise, ScorePoseAtTheTruthMatchesEverythingSeen) {
  const std::vector<MapMarkerPose> arena = testing::ThesisArena();
  const geometry::Pose2 truth{0.4, 0.3, 0.3};
  const std::vector<SeenMarker> seen = See(truth, 0.0, arena, nullptr, 0.0);
  ASSERT_GE(seen.size(), 2u);
  const geometry::Pose2 nearby{0.45, 0.27, 0.35};
  const Candidate c = ScorePose(nearby, seen, arena, LayoutFromMarkers(arena, LayoutOptions{}),
                                View({0.0}), RelocaliseOptions{});
  EXPECT_EQ(c.matched, static_cast<int>(seen.size()));
  EXPECT_TRUE(Near(c.pose, truth));
  EXPECT_LT(c.residual_m, 1e-6);
}

TEST(Relocalise, NearAPredictionTwoWallMarkersDecide) {
  // Facing the south wall from the middle of the arena: two wall markers, which the wall
  // markers of the other side and of the other half of this wall fit as well.
  const std::vector<MapMarkerPose> arena = testing::ThesisArena();
  const Layout layout = LayoutFromMarkers(arena, LayoutOptions{});
  const geometry::Pose2 truth{1.35, 0.95, -M_PI / 2};
  const std::vector<SeenMarker> seen = See(truth, 0.0, arena, nullptr, 0.0);
  ASSERT_EQ(seen.size(), 2u);
  const RelocaliseOptions options;
  const Relocalisation anywhere = Relocalise(seen, arena, layout, View({0.0}), options);
  EXPECT_EQ(anywhere.verdict, Relocalisation::Verdict::kAmbiguous);
  // After a motion the tables predicted a few centimetres and degrees off.
  const PoseGate gate{{1.39, 0.92, -M_PI / 2 + 0.12}, 0.10, 0.25};
  const Relocalisation near = RelocaliseNear(seen, arena, layout, View({0.0}), options, gate);
  ASSERT_EQ(near.verdict, Relocalisation::Verdict::kLocalised) << near.why;
  EXPECT_TRUE(Near(near.chosen()->pose, truth));
  // Predicted far off (30 cm), the truth is not in the gate, nor anything else.
  const PoseGate wrong{{1.05, 0.95, -M_PI / 2}, 0.10, 0.25};
  const Relocalisation off = RelocaliseNear(seen, arena, layout, View({0.0}), options, wrong);
  EXPECT_EQ(off.verdict, Relocalisation::Verdict::kNoMatch);
  // It says where it looked (not "at any pose").
  EXPECT_EQ(off.why,
            "no match: 2 markers seen, at most 0 of them fit the map within 10 cm and 14 deg of "
            "the prediction (2 needed)");
}

}  // namespace
}  // namespace otslam::navigate
