#include "sim/sim_robot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/square_room.h"

namespace otslam::sim {
namespace {

using hal::Motion;
using hal::Seconds;

RobotModel DefaultModel() { return LoadRobotModel(OTSLAM_SOURCE_DIR "/robots/k0073.yaml"); }

SimRobot MakeRobot(const geometry::Pose2& start, std::uint64_t seed = 1,
                   RobotModel model = DefaultModel()) {
  SimOptions options;
  options.start = start;
  options.seed = seed;
  return SimRobot(MakeSquareRoom({0, 0}, {2, 1.2}), std::move(model), options);
}

TEST(SimRobot, TimeAdvancesOnlyInWaits) {
  SimRobot robot = MakeRobot({1.0, 0.6, 0.0});
  hal::Clock& clock = robot.clock();
  EXPECT_EQ(clock.Now(), hal::Timestamp{});
  ASSERT_TRUE(clock.WaitFor(Seconds(0.25)).ok());
  EXPECT_EQ(clock.Now(), Seconds(0.25));
  EXPECT_EQ(robot.steps(), 250);
  ASSERT_TRUE(clock.WaitUntil(Seconds(0.1)).ok());  // in the past: returns at once
  EXPECT_EQ(clock.Now(), Seconds(0.25));
}

TEST(SimRobot, DriveRefusesDurationsOverTheMaximum) {
  SimRobot robot = MakeRobot({1.0, 0.6, 0.0});
  const hal::Status status = robot.drive().Run(Motion::kForward, Seconds(2.5));
  EXPECT_EQ(status.code(), hal::StatusCode::kInvalidArgument);
  EXPECT_NE(status.message().find("refused"), std::string::npos);
  EXPECT_EQ(robot.drive().Run(Motion::kForward, Seconds(-0.1)).code(),
            hal::StatusCode::kInvalidArgument);
  EXPECT_EQ(robot.drive().SetWheelDuty(1.5, 0.0).code(), hal::StatusCode::kInvalidArgument);
  EXPECT_EQ(robot.clock().Now(), hal::Timestamp{});
}

TEST(SimRobot, TimedPrimitivesMoveTheTrueRobotAndRecordIt) {
  SimRobot robot = MakeRobot({0.5, 0.6, 0.0});
  ASSERT_TRUE(robot.drive().Run(Motion::kForward, Seconds(0.5)).ok());
  const hal::Timestamp end = robot.clock().Now();
  EXPECT_NEAR(hal::ToSeconds(end), 0.5, 0.1);  // plus the Pi's timing jitter
  ASSERT_TRUE(robot.clock().WaitFor(Seconds(0.5)).ok());
  const GroundTruth& truth = robot.ground_truth();
  EXPECT_GT(truth.pose.x, 0.6);
  EXPECT_NEAR(truth.pose.y, 0.6, 0.05);
  // Sampled at the primitive's end and in between, times increasing.
  bool has_end = false;
  for (size_t i = 0; i < truth.trajectory.size(); ++i) {
    has_end = has_end || truth.trajectory[i].time == end;
    if (i > 0) {
      EXPECT_GT(truth.trajectory[i].time, truth.trajectory[i - 1].time);
    }
  }
  EXPECT_TRUE(has_end);
  EXPECT_EQ(truth.trajectory.front().time, hal::Timestamp{});
  EXPECT_LT(truth.battery_level, robot.model().battery.nominal_level);
  EXPECT_TRUE(truth.collisions.empty());

  const double yaw_before = truth.pose.yaw;
  ASSERT_TRUE(robot.drive().Run(Motion::kTurnLeft, Seconds(0.3)).ok());
  ASSERT_TRUE(robot.clock().WaitFor(Seconds(0.5)).ok());
  EXPECT_GT(truth.pose.yaw - yaw_before, 0.3);
  ASSERT_TRUE(robot.drive().Run(Motion::kTurnRight, Seconds(0.3)).ok());
  ASSERT_TRUE(robot.clock().WaitFor(Seconds(0.5)).ok());
  EXPECT_NEAR(truth.pose.yaw, yaw_before, 0.3);
}

TEST(SimRobot, DrivingIntoAWallIsACollision) {
  SimRobot robot = MakeRobot({1.6, 0.6, 0.0});
  ASSERT_TRUE(robot.drive().Run(Motion::kForward, Seconds(1.5)).ok());
  const GroundTruth& truth = robot.ground_truth();
  ASSERT_FALSE(truth.collisions.empty());
  EXPECT_EQ(truth.collisions[0].what, "wall 1");
  EXPECT_GT(truth.collisions[0].time, hal::Timestamp{});
  EXPECT_GT(truth.collisions[0].speed_mps, 0.05);
  EXPECT_LT(truth.pose.x, 2.0 - robot.model().chassis.length_m / 2 + 0.003);
}

TEST(SimRobot, PanServoCostsTimeAndKeepsItsRange) {
  SimRobot robot = MakeRobot({1.0, 0.6, 0.0});
  const RobotModel& model = robot.model();
  const hal::PanRange range = robot.pan().Range();
  EXPECT_DOUBLE_EQ(range.min_rad, model.camera.pan_min_rad);
  EXPECT_EQ(robot.pan().SetAngle(range.max_rad + 0.1).code(), hal::StatusCode::kInvalidArgument);
  ASSERT_TRUE(robot.pan().SetAngle(1.0).ok());
  EXPECT_DOUBLE_EQ(robot.pan().Angle(), 1.0);
  EXPECT_NEAR(hal::ToSeconds(robot.clock().Now()),
              1.0 / model.camera.pan_speed_radps + model.camera.pan_settle_s, 0.0011);
  // The camera looks left of the robot: its optical axis (z_C) points along +y in W.
  const Eigen::Vector3d axis = robot.CameraPose().linear().col(2);
  EXPECT_NEAR(axis.x(), std::cos(1.0), 1e-9);
  EXPECT_NEAR(axis.y(), std::sin(1.0), 1e-9);
  EXPECT_NEAR(robot.CameraPose().translation().z(), model.camera.height_m, 1e-12);
}

TEST(SimRobot, UltrasonicSeesTheWallAheadWithNoiseAndMisses) {
  RobotModel model = DefaultModel();
  model.ultrasonic.missed_echo_probability = 0.0;
  SimRobot robot = MakeRobot({1.0, 0.6, 0.0}, 1, model);
  // Sensor at x = 1.0 + 0.11 facing the wall at x = 2.
  const double expected = 2.0 - 1.0 - model.ultrasonic.position_m.x();
  for (int i = 0; i < 5; ++i) {
    auto reading = robot.range().Measure();
    ASSERT_TRUE(reading.ok());
    ASSERT_TRUE(reading->distance_m.has_value());
    EXPECT_NEAR(*reading->distance_m, expected, 5 * model.ultrasonic.noise_sd_m);
    EXPECT_EQ(reading->stamp, robot.clock().Now());
  }
  model.ultrasonic.missed_echo_probability = 1.0;
  SimRobot deaf = MakeRobot({1.0, 0.6, 0.0}, 1, model);
  auto missed = deaf.range().Measure();
  ASSERT_TRUE(missed.ok());
  EXPECT_FALSE(missed->distance_m.has_value());
  model.ultrasonic.missed_echo_probability = 0.0;
  model.ultrasonic.max_range_m = 0.5;
  SimRobot near_sighted = MakeRobot({1.0, 0.6, 0.0}, 1, model);
  EXPECT_FALSE(near_sighted.range().Measure()->distance_m.has_value());
}

TEST(SimRobot, TheConeSeesAnObstacleOffTheAxis) {
  RobotModel model = DefaultModel();
  model.ultrasonic.missed_echo_probability = 0.0;
  model.ultrasonic.noise_sd_m = 0.0;
  SimOptions options;
  options.start = {0.5, 0.6, 0.0};
  World world = MakeSquareRoom({0, 0}, {2, 1.2});
  // A post 0.5 m ahead, 6 cm left of the axis: inside a 15 degree cone, off its centre ray.
  world.boxes.push_back({"post", {0.5 + 0.11 + 0.5, 0.66, 0.0}, {0.02, 0.02, 0.3}});
  SimRobot robot(world, model, options);
  auto reading = robot.range().Measure();
  ASSERT_TRUE(reading->distance_m.has_value());
  EXPECT_LT(*reading->distance_m, 0.6);
}

TEST(SimRobot, SameSeedSameTrajectoryOtherSeedAnother) {
  auto script = [](SimRobot& robot) {
    EXPECT_TRUE(robot.drive().Run(Motion::kForward, Seconds(0.4)).ok());
    EXPECT_TRUE(robot.drive().Run(Motion::kArcLeft, Seconds(0.5)).ok());
    EXPECT_TRUE(robot.pan().SetAngle(0.5).ok());
    EXPECT_TRUE(robot.range().Measure().ok());
    EXPECT_TRUE(robot.drive().Run(Motion::kTurnRight, Seconds(0.3)).ok());
    EXPECT_TRUE(robot.clock().WaitFor(Seconds(0.5)).ok());
  };
  SimRobot a = MakeRobot({0.5, 0.6, 0.0}, 7);
  SimRobot b = MakeRobot({0.5, 0.6, 0.0}, 7);
  SimRobot c = MakeRobot({0.5, 0.6, 0.0}, 8);
  script(a);
  script(b);
  script(c);
  const auto& ta = a.ground_truth().trajectory;
  const auto& tb = b.ground_truth().trajectory;
  ASSERT_EQ(ta.size(), tb.size());
  for (size_t i = 0; i < ta.size(); ++i) {
    EXPECT_EQ(ta[i].time, tb[i].time);
    EXPECT_EQ(ta[i].pose.x, tb[i].pose.x);  // bit for bit
    EXPECT_EQ(ta[i].pose.y, tb[i].pose.y);
    EXPECT_EQ(ta[i].pose.yaw, tb[i].pose.yaw);
  }
  EXPECT_NE(a.ground_truth().pose.x, c.ground_truth().pose.x);
}

}  // namespace
}  // namespace otslam::sim
