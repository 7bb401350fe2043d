// The overhead rig (core/motion/overhead_rig.h) on the simulator, its FixedCamera standing in
// for any hal::Camera: the floor measured from the world's floor marker against the camera's
// true pose, and the tables `otslam characterize` prints against the simulator's ground truth
// of the same runs, from the rig the command builds and from a tilted camera nobody measured.
// A few rows and runs: the full 300-run sweep is the command itself.
#include "sim/overhead_rig.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim/motion_experiment.h"
#include "sim/sim_config.h"

namespace otslam::sim {
namespace {

using ::testing::HasSubstr;

constexpr double kDeg = std::numbers::pi / 180.0;

std::unique_ptr<SimRobot> CharacterizationRobot() {
  return OpenSimRobot(LoadSimConfig(OTSLAM_SOURCE_DIR "/scenarios/characterize.yaml"));
}

markers::DetectorOptions DetectorFor(const SimRobot& robot) {
  markers::DetectorOptions detector = markers::DefaultDetectorOptions();
  detector.marker_side_m = robot.model().back_marker.side_m;
  return detector;
}

// A webcam on a stand: 1.3 m up, 0.15 m to the side of the floor's centre, leaning 12 degrees
// towards it, image right along the robot's start heading.
Eigen::Isometry3d TiltedCamera() {
  Eigen::Isometry3d T = LookingDown({0.0, 0.15}, 1.3, std::numbers::pi / 2);
  T.linear() = T.linear() * Eigen::AngleAxisd(-12 * kDeg, Eigen::Vector3d::UnitX());
  return T;
}

// The camera's height over the floor and tilt as the floor marker gave them, against the truth.
void ExpectFloorMatches(const motion::FloorReference& floor,
                        const Eigen::Isometry3d& T_world_camera) {
  const double true_tilt = std::acos(-T_world_camera.linear()(2, 2));
  std::printf("floor: camera %.4f m up (true %.4f), tilted %.2f deg (true %.2f), %d photos\n",
              floor.camera_height_m, T_world_camera.translation().z(), floor.camera_tilt_rad / kDeg,
              true_tilt / kDeg, floor.photos_seen);
  EXPECT_EQ(floor.photos_seen, SimOverheadOptions{}.floor.photos);
  // A 10 cm marker from 1.1-1.3 m (about 50 px): its distance is good to a few millimetres,
  // its tilt to a degree or two (the planar pose is weakly determined from straight above).
  EXPECT_NEAR(floor.camera_height_m, T_world_camera.translation().z(), 0.01);
  EXPECT_NEAR(floor.camera_tilt_rad, true_tilt, 2.5 * kDeg);
}

// Runs the rig on `robot` and compares each row with the true motion of the same runs, row by
// row: the camera's mean and standard deviation against the truth's.
void ExpectTablesMatchTheTruth(SimRobot& robot, SimOverheadRig& rig,
                               const motion::CharacterizationOptions& options, double tolerance_cm,
                               double tolerance_deg) {
  auto result = motion::RunCameraCharacterization(rig.rig, options);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  ASSERT_EQ(result->runs_without_marker, 0);
  ASSERT_EQ(rig.truth->battery_levels.size(), 3u * options.durations_s.size() * options.runs);
  const auto truth = TrueTablesOfTheRuns(rig, robot, options, result->runs_without_marker);

  for (motion::MotionKind kind : motion::kMotionKinds) {
    const auto& rows = result->tables[static_cast<int>(kind)];
    const auto& true_rows = truth[static_cast<int>(kind)];
    ASSERT_EQ(rows.size(), options.durations_s.size());
    ASSERT_EQ(true_rows.size(), rows.size());
    for (size_t i = 0; i < rows.size(); ++i) {
      const motion::MotionRow& camera_row = rows[i];
      const motion::MotionRow& true_row = true_rows[i];
      const std::string what =
          std::string(motion::MotionKindName(kind)) + " " + std::to_string(camera_row.t_s) + " s";
      std::printf(
          "%-8s %.1f s: camera %7.2f (%.2f) deg %6.2f (%.2f) cm, truth %7.2f (%.2f) deg %6.2f "
          "(%.2f) cm\n",
          motion::MotionKindName(kind), camera_row.t_s, camera_row.deg_mean, camera_row.deg_sd,
          camera_row.cm_mean, camera_row.cm_sd, true_row.deg_mean, true_row.deg_sd,
          true_row.cm_mean, true_row.cm_sd);
      EXPECT_NEAR(camera_row.cm_mean, true_row.cm_mean, tolerance_cm) << what;
      EXPECT_NEAR(camera_row.cm_sd, true_row.cm_sd, tolerance_cm) << what;
      EXPECT_NEAR(camera_row.deg_mean, true_row.deg_mean, tolerance_deg) << what;
      EXPECT_NEAR(camera_row.deg_sd, true_row.deg_sd, tolerance_deg) << what;
      // The runs moved: a test of a robot standing still would pass on anything.
      EXPECT_GT(std::abs(true_row.cm_mean) + std::abs(true_row.deg_mean), 1.0) << what;
    }
  }
}

// The rig `otslam characterize --backend sim` builds.
TEST(OverheadRig, CameraTablesMatchTheTruePosesOfTheSameRuns) {
  auto robot = CharacterizationRobot();
  const SimOverheadOptions rig_options;
  auto rig = OpenSimOverheadRig(*robot, rig_options, DetectorFor(*robot));
  ASSERT_TRUE(rig.ok()) << rig.status().ToString();
  ExpectFloorMatches(rig->floor, rig_options.T_world_camera);
  motion::CharacterizationOptions options;
  options.runs = 3;
  options.durations_s = {0.3, 1.0};
  options.detector = DetectorFor(*robot);
  // The marker's pose from 1.1 m (about 1.8 mm per pixel) came within 0.07 degree and 0.03 cm
  // of the truth in every row when this test was written; allowed: 0.2 degree, 0.1 cm.
  ExpectTablesMatchTheTruth(*robot, *rig, options, 0.1, 0.2);
}

// The same measurement from a camera standing higher, off to the side and leaning 12 degrees:
// the floor marker gives the plane, and nobody told the rig the camera's pose.
TEST(OverheadRig, ATiltedCameraMeasuresTheSameMotion) {
  auto robot = CharacterizationRobot();
  SimOverheadOptions rig_options;
  rig_options.T_world_camera = TiltedCamera();
  auto rig = OpenSimOverheadRig(*robot, rig_options, DetectorFor(*robot));
  ASSERT_TRUE(rig.ok()) << rig.status().ToString();
  ExpectFloorMatches(rig->floor, rig_options.T_world_camera);
  motion::CharacterizationOptions options;
  options.runs = 2;
  options.durations_s = {0.6};
  options.detector = DetectorFor(*robot);
  // Within 0.14 degree and 0.01 cm of the truth when this test was written; the same bar as
  // straight down.
  ExpectTablesMatchTheTruth(*robot, *rig, options, 0.1, 0.2);
}

TEST(OverheadRig, SaysSoWhenTheFloorMarkerIsNotInView) {
  auto robot = CharacterizationRobot();
  SimOverheadOptions rig_options;
  rig_options.T_world_camera = LookingDown({1.5, 1.5}, 1.1, 0.0);  // over an empty corner
  rig_options.floor.photos = 2;
  auto rig = OpenSimOverheadRig(*robot, rig_options, DetectorFor(*robot));
  ASSERT_FALSE(rig.ok());
  EXPECT_EQ(rig.status().code(), hal::StatusCode::kUnavailable);
  EXPECT_THAT(rig.status().message(),
              HasSubstr("did not see floor marker 2 in 2 photos: lay it flat on the floor"));
}

}  // namespace
}  // namespace otslam::sim
