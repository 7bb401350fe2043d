#include "sim/faults.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "core/io/input_error.h"
#include "sim/sim_robot.h"
#include "sim/square_room.h"
#include "sim/world_loader.h"

namespace otslam::sim {
namespace {

using hal::Motion;
using hal::Seconds;

// In the 2 x 1.2 m square room, facing the east wall 0.6 m away.
SimRobot MakeRobot(const FaultOptions& faults, std::uint64_t seed = 1) {
  SimOptions options;
  options.start = {1.4, 0.6, 0.0};
  options.seed = seed;
  options.faults = faults;
  return SimRobot(MakeSquareRoom({0, 0}, {2, 1.2}),
                  LoadRobotModel(OTSLAM_SOURCE_DIR "/robots/k0073.yaml"), options);
}

std::string LoadError(const std::string& yaml) {
  try {
    LoadFaultOptions(io::YamlField::LoadString(yaml, "scenario.yaml").Required("faults"));
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Faults, TheSectionReadsEveryFault) {
  const FaultOptions f = LoadFaultOptions(
      io::YamlField::LoadString("faults:\n"
                                "  ultrasonic: {missed_echo_probability: 0.2,\n"
                                "               spurious_echo_probability: 0.1,\n"
                                "               spurious_range_m: [0.1, 0.2]}\n"
                                "  camera: {dropped_photo_probability: 0.05,\n"
                                "           black_photo_probability: 0.1,\n"
                                "           blurred_photo_probability: 0.3,\n"
                                "           blur_length_px: 5}\n"
                                "  lighting: {glare_markers: [P1, P2],\n"
                                "             shadow_markers: [O4]}\n"
                                "  posters:\n"
                                "    - {shape: foreign, beside: P3, offset: -0.3}\n"
                                "    - {shape: play, beside: P1, offset: 0.35,\n"
                                "       size: 0.2}\n"
                                "  drive: {left_speed_factor: 0.8, right_scrape_n: 0.4}\n"
                                "  battery: {sag_per_minute: 0.1}\n"
                                "  servo: {jitter_sd_deg: 3}\n",
                                "scenario.yaml")
          .Required("faults"));
  EXPECT_DOUBLE_EQ(f.ultrasonic.missed_echo_probability, 0.2);
  EXPECT_DOUBLE_EQ(f.ultrasonic.spurious_max_m, 0.2);
  EXPECT_DOUBLE_EQ(f.camera.black_photo_probability, 0.1);
  EXPECT_DOUBLE_EQ(f.camera.blurred_photo_probability, 0.3);
  EXPECT_DOUBLE_EQ(f.camera.blur_length_px, 5.0);
  EXPECT_EQ(f.lighting.glare_markers, (std::vector<std::string>{"P1", "P2"}));
  EXPECT_EQ(f.lighting.shadow_markers, std::vector<std::string>{"O4"});
  ASSERT_EQ(f.posters.size(), 2u);
  EXPECT_EQ(f.posters[0].shape, Poster::Shape::kForeign);
  EXPECT_EQ(f.posters[0].beside, "P3");
  EXPECT_DOUBLE_EQ(f.posters[0].offset_m, -0.3);
  EXPECT_DOUBLE_EQ(f.posters[0].side_m, 0.10);
  EXPECT_EQ(f.posters[1].shape, Poster::Shape::kPlay);
  EXPECT_DOUBLE_EQ(f.posters[1].side_m, 0.2);
  EXPECT_DOUBLE_EQ(f.drive.left_speed_factor, 0.8);
  EXPECT_DOUBLE_EQ(f.drive.right_speed_factor, 1.0);
  EXPECT_DOUBLE_EQ(f.drive.left_scrape_n, 0.0);
  EXPECT_DOUBLE_EQ(f.drive.right_scrape_n, 0.4);
  EXPECT_DOUBLE_EQ(f.battery.sag_per_minute, 0.1);
  EXPECT_NEAR(f.servo.jitter_sd_rad, 3 * M_PI / 180, 1e-12);
  EXPECT_TRUE(f.IsValid(nullptr));
}

TEST(Faults, BadSectionsNameTheField) {
  EXPECT_THAT(LoadError("faults:\n  camera: {dropped_photo_probability: 1.5}\n"),
              ::testing::HasSubstr("scenario.yaml:2: field 'faults.camera.dropped_photo_"
                                   "probability': expected a number from 0 to 1, got 1.5"));
  EXPECT_THAT(
      LoadError("faults:\n  drive: {left_scrape_n: 3}\n"),
      ::testing::HasSubstr("field 'faults.drive.left_scrape_n': expected a number from 0 to 2"));
  EXPECT_THAT(LoadError("faults:\n  servo: {jitter_deg: 3}\n"),
              ::testing::HasSubstr("field 'faults.servo.jitter_deg': unknown key"));
  EXPECT_THAT(LoadError("faults:\n  ultrasonic: {missed_echo_probability: 0.6,\n"
                        "               spurious_echo_probability: 0.6}\n"),
              ::testing::HasSubstr("expected missed_echo_probability + "
                                   "spurious_echo_probability <= 1"));
  EXPECT_THAT(LoadError("faults:\n  ultrasonic: {spurious_range_m: [0.3, 0.1]}\n"),
              ::testing::HasSubstr("expected [min, max] with 0 < min <= max"));
  EXPECT_THAT(LoadError("faults:\n  posters:\n    - {shape: square, beside: P1, offset: 0}\n"),
              ::testing::HasSubstr("scenario.yaml:3: field 'faults.posters[0].shape': expected "
                                   "play, foreign or lookalike, got 'square'"));
  EXPECT_THAT(LoadError("faults:\n  posters:\n    - {shape: play, offset: 0}\n"),
              ::testing::HasSubstr("field 'faults.posters[0].beside': missing"));
  EXPECT_THAT(
      LoadError("faults:\n  camera: {blur_length_px: 0}\n"),
      ::testing::HasSubstr("field 'faults.camera.blur_length_px': expected a number from 1"));
  EXPECT_THAT(LoadError("faults:\n  lighting: {glare: [P1]}\n"),
              ::testing::HasSubstr("field 'faults.lighting.glare': unknown key"));
  EXPECT_THAT(LoadError("faults:\n  wheel: {}\n"),
              ::testing::HasSubstr("field 'faults.wheel': unknown key"));
}

// The wall is 0.6 m ahead: every echo lost, then every echo a made-up near one.
TEST(Faults, EchoesAreLostOrMadeUp) {
  FaultOptions faults;
  SimRobot clean = MakeRobot(faults);
  ASSERT_NEAR(clean.range().Measure()->distance_m.value_or(0), 0.49, 0.02);  // from the sensor
  faults.ultrasonic.missed_echo_probability = 1.0;
  SimRobot deaf = MakeRobot(faults);
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(deaf.range().Measure()->distance_m);
  faults.ultrasonic = {
      .spurious_echo_probability = 1.0, .spurious_min_m = 0.1, .spurious_max_m = 0.2};
  SimRobot haunted = MakeRobot(faults);
  for (int i = 0; i < 5; ++i) {
    const std::optional<double> d = haunted.range().Measure()->distance_m;
    ASSERT_TRUE(d);
    EXPECT_GE(*d, 0.1);
    EXPECT_LE(*d, 0.2);
  }
}

TEST(Faults, PhotosAreDroppedOrBlack) {
  FaultOptions faults;
  faults.camera.dropped_photo_probability = 1.0;
  SimRobot dropping = MakeRobot(faults);
  const hal::Result<hal::Photo> none = dropping.camera().Capture();
  EXPECT_EQ(none.status().code(), hal::StatusCode::kTimeout);
  EXPECT_THAT(none.status().message(), ::testing::HasSubstr("dropped photo"));
  EXPECT_GT(dropping.clock().Now(), hal::Timestamp{});  // the wait for it cost time

  faults.camera = {.black_photo_probability = 1.0};
  SimRobot black = MakeRobot(faults);
  const hal::Result<hal::Photo> photo = black.camera().Capture();
  ASSERT_TRUE(photo.ok());
  EXPECT_EQ(photo->image.cols, 640);
  EXPECT_EQ(cv::countNonZero(photo->image.reshape(1)), 0);
}

// Half speed on the left: a forward run curves to the left (yaw grows) and goes less far.
TEST(Faults, ASlowerSideCurvesTheRobot) {
  auto after_forward = [](const FaultOptions& faults) {
    SimRobot robot = MakeRobot(faults);
    robot.PlaceRobot({0.4, 0.6, 0.0});
    EXPECT_TRUE(robot.drive().Run(Motion::kForward, Seconds(0.5)).ok());
    EXPECT_TRUE(robot.clock().WaitFor(Seconds(0.5)).ok());
    return robot.ground_truth().pose;
  };
  const geometry::Pose2 straight = after_forward({});
  FaultOptions faults;
  faults.drive.left_speed_factor = 0.5;
  const geometry::Pose2 curved = after_forward(faults);
  EXPECT_NEAR(straight.yaw, 0.0, 0.05);
  EXPECT_GT(curved.yaw, straight.yaw + 0.2);
  EXPECT_LT(curved.x, straight.x);
  faults.drive = {.left_speed_factor = 0.0, .right_speed_factor = 0.0};
  EXPECT_NEAR(after_forward(faults).x, 0.4, 1e-3);  // both sides stalled
}

// A wheel touching a wall: the rub on the left wheels drags that side, the robot turns toward
// it and goes less far; turning in place it turns less.
TEST(Faults, AScrapeDragsItsSide) {
  auto after = [](const FaultOptions& faults, Motion motion) {
    SimRobot robot = MakeRobot(faults);
    robot.PlaceRobot({0.4, 0.6, 0.0});
    EXPECT_TRUE(robot.drive().Run(motion, Seconds(0.5)).ok());
    EXPECT_TRUE(robot.clock().WaitFor(Seconds(0.5)).ok());
    return robot.ground_truth().pose;
  };
  FaultOptions scraping;
  scraping.drive.left_scrape_n = 1.0;
  const geometry::Pose2 straight = after({}, Motion::kForward);
  const geometry::Pose2 dragged = after(scraping, Motion::kForward);
  EXPECT_GT(dragged.yaw, straight.yaw + 0.05);
  EXPECT_LT(dragged.x, straight.x - 0.005);
  const geometry::Pose2 turned = after({}, Motion::kTurnLeft);
  EXPECT_LT(std::abs(after(scraping, Motion::kTurnLeft).yaw), std::abs(turned.yaw) - 0.05);
  // Standing still, nothing moves it.
  SimRobot still = MakeRobot(scraping);
  still.PlaceRobot({0.4, 0.6, 0.0});
  ASSERT_TRUE(still.clock().WaitFor(Seconds(1.0)).ok());
  EXPECT_NEAR(still.ground_truth().pose.x, 0.4, 1e-6);
  EXPECT_NEAR(still.ground_truth().pose.yaw, 0.0, 1e-6);
}

TEST(Faults, TheBatterySags) {
  FaultOptions faults;
  faults.battery.sag_per_minute = 0.2;
  SimRobot sagging = MakeRobot(faults);
  SimRobot clean = MakeRobot({});
  for (SimRobot* robot : {&sagging, &clean}) ASSERT_TRUE(robot->clock().WaitFor(Seconds(60)).ok());
  EXPECT_NEAR(clean.ground_truth().battery_level - sagging.ground_truth().battery_level, 0.2, 1e-6);
}

// The HAL reports where the servo was sent; the truth is where it ended.
TEST(Faults, TheServoJitters) {
  FaultOptions faults;
  faults.servo.jitter_sd_rad = 3 * M_PI / 180;
  SimRobot robot = MakeRobot(faults);
  double worst = 0.0;
  for (double angle : {0.5, -0.5, 1.0, 0.0, 0.7}) {
    ASSERT_TRUE(robot.pan().SetAngle(angle).ok());
    EXPECT_EQ(robot.pan().Angle(), angle);
    worst = std::max(worst, std::abs(robot.ground_truth().pan_rad - angle));
  }
  EXPECT_GT(worst, 0.5 * M_PI / 180);
  EXPECT_LT(worst, 15 * M_PI / 180);
  SimRobot steady = MakeRobot({});
  ASSERT_TRUE(steady.pan().SetAngle(0.5).ok());
  EXPECT_EQ(steady.ground_truth().pan_rad, 0.5);
}

// The same seed gives the same faults; the faults leave the robot's own noise alone.
TEST(Faults, SeededAndApartFromTheRobotsNoise) {
  FaultOptions faults;
  faults.ultrasonic.missed_echo_probability = 0.5;
  auto pattern = [&](std::uint64_t seed) {
    SimRobot robot = MakeRobot(faults, seed);
    std::string heard;
    for (int i = 0; i < 32; ++i) heard += robot.range().Measure()->distance_m ? '1' : '0';
    return heard;
  };
  EXPECT_EQ(pattern(3), pattern(3));
  EXPECT_NE(pattern(3), pattern(4));
  SimRobot clean = MakeRobot({}, 3), deaf = MakeRobot(faults, 3);
  for (SimRobot* robot : {&clean, &deaf}) {
    ASSERT_TRUE(robot->drive().Run(Motion::kForward, Seconds(0.3)).ok());
    (void)robot->range().Measure();
    ASSERT_TRUE(robot->drive().Run(Motion::kTurnLeft, Seconds(0.3)).ok());
  }
  EXPECT_EQ(clean.ground_truth().pose.x, deaf.ground_truth().pose.x);
  EXPECT_EQ(clean.ground_truth().pose.yaw, deaf.ground_truth().pose.yaw);
}

}  // namespace
}  // namespace otslam::sim
