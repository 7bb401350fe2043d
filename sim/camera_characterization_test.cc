// `otslam characterize`'s camera path against the simulator's ground truth: the same runs
// measured twice, once by detecting the back marker in the overhead photos (what the thesis
// did and what the command prints) and once from the robot's true poses. A few rows and runs:
// the full 300-run sweep is the command itself.
#include "sim/camera_characterization.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim/fixed_camera.h"
#include "sim/sim_config.h"

namespace otslam::sim {
namespace {

// The rig `otslam characterize --backend sim` builds (tools/otslam/cmd_characterize.cc): the
// thesis camera 1.1 m above the floor's centre, straight runs starting 25 cm before it.
TEST(CameraCharacterization, CameraTablesMatchTheTruePosesOfTheSameRuns) {
  auto robot = OpenSimRobot(LoadSimConfig(OTSLAM_SOURCE_DIR "/scenarios/characterize.yaml"));
  const camera::CameraModel overhead_model = camera::ThesisCamera();
  FixedCamera overhead(*robot, LookingDown({0.0, 0.0}, 1.1, std::numbers::pi / 2), overhead_model,
                       0.1);
  // The true motion of each run, read where the rig puts the robot back: the pose it leaves
  // is the previous run's end.
  std::vector<MotionMeasure> truth;
  geometry::Pose2 start;
  MotionKind last_kind = MotionKind::kTurn;
  bool first = true;
  auto record_previous_run = [&]() {
    if (!first) {
      truth.push_back(MeasureFromPoses(last_kind, start, robot->ground_truth().pose,
                                       robot->model().back_marker.position_m));
    }
    first = false;
  };
  CharacterizationRig rig;
  rig.robot = robot.get();
  rig.overhead = &overhead;
  rig.overhead_model = overhead_model;
  rig.reposition = [&](MotionKind kind) {
    record_previous_run();
    robot->PlaceRobot({kind == MotionKind::kStraight ? -0.25 : 0.0, 0.0, 0.0});
    start = robot->ground_truth().pose;
    last_kind = kind;
    return hal::Status::Ok();
  };
  CharacterizationOptions options;
  options.runs = 3;
  options.durations_s = {0.3, 1.0};
  options.detector.marker_side_m = robot->model().back_marker.side_m;
  auto result = RunCameraCharacterization(rig, options);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  record_previous_run();
  ASSERT_EQ(result->runs_without_marker, 0);
  ASSERT_EQ(truth.size(), 3u * 2u * 3u);

  // Row by row: the camera's mean and standard deviation against the truth's, over the same
  // runs. The marker's pose from 1.1 m (about 1.8 mm per pixel) came within 0.07 degree and
  // 0.03 cm of the truth in every row when this test was written; allowed: 0.2 degree, 0.1 cm.
  constexpr double kCm = 0.1, kDeg = 0.2;
  size_t k = 0;
  for (MotionKind kind : kMotionKinds) {
    const auto& rows = result->tables[static_cast<int>(kind)];
    ASSERT_EQ(rows.size(), options.durations_s.size());
    for (const MotionRow& camera_row : rows) {
      const std::vector<MotionMeasure> runs(truth.begin() + k, truth.begin() + k + options.runs);
      k += options.runs;
      const MotionRow true_row = Summarize(camera_row.t_s, runs);
      const std::string what =
          std::string(MotionKindName(kind)) + " " + std::to_string(camera_row.t_s) + " s";
      std::printf(
          "%-8s %.1f s: camera %7.2f (%.2f) deg %6.2f (%.2f) cm, truth %7.2f (%.2f) deg %6.2f "
          "(%.2f) cm\n",
          MotionKindName(kind), camera_row.t_s, camera_row.deg_mean, camera_row.deg_sd,
          camera_row.cm_mean, camera_row.cm_sd, true_row.deg_mean, true_row.deg_sd,
          true_row.cm_mean, true_row.cm_sd);
      EXPECT_NEAR(camera_row.cm_mean, true_row.cm_mean, kCm) << what;
      EXPECT_NEAR(camera_row.cm_sd, true_row.cm_sd, kCm) << what;
      EXPECT_NEAR(camera_row.deg_mean, true_row.deg_mean, kDeg) << what;
      EXPECT_NEAR(camera_row.deg_sd, true_row.deg_sd, kDeg) << what;
      // The runs moved: a test of a robot standing still would pass on anything.
      EXPECT_GT(std::abs(true_row.cm_mean) + std::abs(true_row.deg_mean), 1.0) << what;
    }
  }
}

}  // namespace
}  // namespace otslam::sim
