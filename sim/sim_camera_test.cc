// The robot's camera as the core sees it through hal::Camera: photos rendered from the true
// camera pose at mid-exposure, which the real detector reads back as the world's markers, and
// bit-identical for the same seed (the simulator's determinism covers the images too).
#include <gtest/gtest.h>

#include <functional>
#include <string_view>

#include "core/markers/detector.h"
#include "sim/sim_robot.h"
#include "sim/world_loader.h"

namespace otslam::sim {
namespace {

SimRobot ArenaRobot(std::uint64_t seed) {
  SimOptions options;
  // 30 cm off the south wall, facing the east wall's P3 1.5 m ahead (worlds/thesis-arena.yaml).
  options.start = {0.5, 0.3, 0.0};
  options.seed = seed;
  return SimRobot(LoadWorld(OTSLAM_SOURCE_DIR "/worlds/thesis-arena.yaml"),
                  LoadRobotModel(OTSLAM_SOURCE_DIR "/robots/k0073.yaml"), options);
}

size_t Hash(const cv::Mat& image) {
  return std::hash<std::string_view>()(std::string_view(reinterpret_cast<const char*>(image.data),
                                                        image.total() * image.elemSize()));
}

TEST(SimCamera, PhotoIsStampedMidExposureAndCostsItsTime) {
  SimRobot robot = ArenaRobot(1);
  hal::Result<hal::Photo> photo = robot.camera().Capture();
  ASSERT_TRUE(photo.ok()) << photo.status().ToString();
  EXPECT_EQ(photo->image.cols, 640);
  EXPECT_EQ(photo->image.rows, 480);
  EXPECT_EQ(photo->number, 1);
  const double exposure_s = robot.model().camera.photo_time_s;
  EXPECT_NEAR(hal::ToSeconds(photo->stamp), exposure_s / 2, 1e-3);
  EXPECT_NEAR(hal::ToSeconds(robot.clock().Now()), exposure_s, 1e-3);
}

TEST(SimCamera, DetectorFindsTheTrueMarkersWhereTheyAre) {
  SimRobot robot = ArenaRobot(1);
  hal::Result<hal::Photo> photo = robot.camera().Capture();
  ASSERT_TRUE(photo.ok()) << photo.status().ToString();
  const auto detections =
      markers::DetectMarkers(photo->image, robot.camera_model(), markers::DefaultDetectorOptions());
  ASSERT_FALSE(detections.empty());
  const Eigen::Isometry3d T_world_camera = robot.CameraPose();
  for (const markers::MarkerDetection& d : detections) {
    const Eigen::Vector3d seen = T_world_camera * d.T_camera_marker.translation();
    double nearest = 1e9;
    int nearest_id = 0;
    for (const PlacedMarker& m : robot.ground_truth().world.markers) {
      const double distance = (m.T_world_marker.translation() - seen).norm();
      if (distance < nearest) {
        nearest = distance;
        nearest_id = m.id;
      }
    }
    EXPECT_LT(nearest, 0.02) << "detection of ID " << d.id << " at " << seen.transpose();
    EXPECT_EQ(d.id, nearest_id);
  }
}

TEST(SimCamera, SameSeedSamePhotoOtherSeedOtherNoise) {
  SimRobot a = ArenaRobot(7);
  SimRobot b = ArenaRobot(7);
  SimRobot c = ArenaRobot(8);
  hal::Result<hal::Photo> pa = a.camera().Capture();
  hal::Result<hal::Photo> pb = b.camera().Capture();
  hal::Result<hal::Photo> pc = c.camera().Capture();
  ASSERT_TRUE(pa.ok() && pb.ok() && pc.ok());
  EXPECT_EQ(Hash(pa->image), Hash(pb->image));
  EXPECT_NE(Hash(pa->image), Hash(pc->image));
}

// Photos and range readings draw from their own streams (sim/random_streams.h): a run with
// more of them moves exactly as the same run without. The overhead rig's photos (RenderView)
// cost no robot time, so the trajectory is bit-identical; a robot-camera photo and a range
// reading cost robot time at rest, so the run that waits as long instead is.
TEST(SimCamera, ExtraPhotosLeaveTheMotionsAlone) {
  auto drive = [](SimRobot& robot, const std::function<void()>& between) {
    for (hal::Motion m : {hal::Motion::kForward, hal::Motion::kTurnLeft, hal::Motion::kArcRight}) {
      between();
      EXPECT_TRUE(robot.drive().Run(m, hal::Seconds(0.3)).ok());
      EXPECT_TRUE(robot.clock().WaitFor(hal::Seconds(0.3)).ok());
    }
    return robot.ground_truth().pose;
  };
  auto same = [](const geometry::Pose2& a, const geometry::Pose2& b) {
    return a.x == b.x && a.y == b.y && a.yaw == b.yaw;
  };
  SimRobot plain = ArenaRobot(5), overhead = ArenaRobot(5), looking = ArenaRobot(5),
           waiting = ArenaRobot(5), other_seed = ArenaRobot(6);
  const Eigen::Isometry3d above = overhead.CameraPose();
  const geometry::Pose2 with_views = drive(overhead, [&] {
    for (int i = 0; i < 5; ++i) (void)overhead.RenderView(above, overhead.camera_model(), true);
  });
  EXPECT_TRUE(same(drive(plain, [] {}), with_views));
  const geometry::Pose2 with_photos = drive(looking, [&] {
    EXPECT_TRUE(looking.camera().Capture().ok());
    EXPECT_TRUE(looking.range().Measure().ok());
  });
  const RobotModel& model = waiting.model();
  const hal::Duration both =
      hal::Seconds(model.camera.photo_time_s) + hal::Seconds(model.ultrasonic.measure_time_s);
  EXPECT_TRUE(
      same(drive(waiting, [&] { EXPECT_TRUE(waiting.clock().WaitFor(both).ok()); }), with_photos));
  EXPECT_FALSE(same(drive(other_seed, [] {}), with_views));
}

}  // namespace
}  // namespace otslam::sim
