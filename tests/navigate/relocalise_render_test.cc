// Relocalisation on real photos: the simulator renders the pan sweep (-90 ... 90 degrees in
// 30-degree steps) from random poses in the thesis arena, the detector finds the markers, and
// the constellation is matched against the world's own markers. A sweep alone (and a second one
// after a half turn) is often ambiguous here, the arena being symmetric under a half turn but
// for its box markers: it must then say so and keep the truth among its candidates, and never
// be confidently wrong. The whole procedure on the robot, with its moves, is
// look_around_test.cc (the quality bar of 9 of 10 poses).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/markers/detector.h"
#include "core/navigate/occupancy_grid.h"
#include "core/navigate/relocalise.h"
#include "sim/camera_mount.h"
#include "sim/nav_layout.h"
#include "sim/renderer.h"
#include "sim/robot_model.h"
#include "sim/world_loader.h"

namespace otslam {
namespace {

const std::filesystem::path kSource = OTSLAM_SOURCE_DIR;

struct Rig {
  sim::World world = sim::LoadWorld(kSource / "worlds/thesis-arena.yaml");
  sim::RobotModel robot = sim::LoadRobotModel(kSource / "robots/k0073.yaml");
  camera::CameraModel camera = camera::ThesisCamera();
  sim::Renderer renderer{world};
  std::mt19937_64 rng{11};

  localise::CameraMount Mount() const {
    localise::CameraMount mount;  // the optical centre on the pan axis (sim/camera_mount.h)
    mount.forward_m = mount.pan_axis_forward_m = robot.camera.forward_m;
    mount.height_m = robot.camera.height_m;
    return mount;
  }
  std::vector<navigate::SeenMarker> Photograph(const geometry::Pose2& pose, double pan,
                                               int number) {
    const cv::Mat photo =
        renderer.RenderCamera(sim::CameraPoseInWorld(pose, pan, robot.camera), camera, rng);
    return navigate::SeenInPhoto(
        markers::DetectMarkers(photo, camera, markers::DefaultDetectorOptions()), Mount(), pan,
        number);
  }
};

bool Correct(const geometry::Pose2& a, const geometry::Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) < 0.05 &&
         std::abs(geometry::WrapAngle(a.yaw - b.yaw)) < 5.0 * M_PI / 180.0;
}

TEST(RelocaliseRendered, AmbiguousOrRightNeverConfidentlyWrong) {
  Rig rig;
  const std::vector<navigate::MapMarkerPose> map = sim::MarkersOfWorld(rig.world);
  const navigate::Layout layout = sim::LayoutOfWorld(rig.world);
  const navigate::OccupancyGrid grid(layout, navigate::GridOptions{});
  navigate::ViewModel view;
  view.camera = rig.camera;
  view.mount = rig.Mount();
  for (int deg = -90; deg <= 90; deg += 30) view.pans_rad.push_back(deg * M_PI / 180.0);

  std::mt19937 pick(2022);
  std::uniform_real_distribution<double> x(0.0, 2.0), y(0.0, 1.2), yaw(-M_PI, M_PI);
  int correct = 0, wrong = 0, refused = 0, photo = 0;
  for (int trial = 0; trial < 10; ++trial) {
    geometry::Pose2 truth;
    do {
      truth = {x(pick), y(pick), yaw(pick)};
    } while (!grid.SafeAt({truth.x, truth.y}));
    // A sweep; when it is ambiguous, a second one after a half turn (as LookAndRelocalise does
    // on the robot, tested in look_around_test.cc), judged on its own.
    navigate::Relocalisation r;
    for (int stop = 0; stop < 2; ++stop) {
      if (stop == 1) truth.yaw = geometry::WrapAngle(truth.yaw + M_PI);
      std::vector<navigate::SeenMarker> seen;
      for (double pan : view.pans_rad) {
        const std::vector<navigate::SeenMarker> more = rig.Photograph(truth, pan, ++photo);
        seen.insert(seen.end(), more.begin(), more.end());
      }
      r = navigate::Relocalise(seen, map, layout, view, navigate::RelocaliseOptions{});
      std::printf("pose %d at (%.2f, %.2f, %.0f deg): %zu seen, %s\n", trial, truth.x, truth.y,
                  truth.yaw * 180 / M_PI, seen.size(), r.why.c_str());
      if (r.verdict != navigate::Relocalisation::Verdict::kAmbiguous) break;
    }
    if (!r.chosen()) {
      ++refused;
      if (r.verdict == navigate::Relocalisation::Verdict::kAmbiguous) {
        EXPECT_TRUE(Correct(r.candidates[0].pose, truth) || Correct(r.candidates[1].pose, truth))
            << r.why;
      }
    } else if (Correct(r.chosen()->pose, truth)) {
      ++correct;
    } else {
      ++wrong;
    }
  }
  std::printf("correct %d, refused %d, wrong %d of 10\n", correct, refused, wrong);
  EXPECT_EQ(wrong, 0);
  EXPECT_GE(correct, 4);  // measured 5 of 10 (seed 2022), the rest ambiguous
}

}  // namespace
}  // namespace otslam
