#include "sim/skid_steer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "sim/robot_model.h"
#include "sim/square_room.h"

namespace otslam::sim {
namespace {

RobotModel DefaultModel() { return LoadRobotModel(OTSLAM_SOURCE_DIR "/robots/k0073.yaml"); }

// Steps the physics for `seconds` at the given duties, then lets it settle for 1 s braked.
void Drive(SkidSteer& physics, const RobotModel& model, double left, double right, double seconds) {
  physics.SetDuty(left, right);
  for (int i = 0; i < std::lround(seconds / model.physics_step_s); ++i) physics.Step(1.0);
  physics.SetDuty(0.0, 0.0);
  for (int i = 0; i < std::lround(1.0 / model.physics_step_s); ++i) physics.Step(1.0);
}

TEST(SkidSteer, StraightDriveGoesStraightAndStops) {
  const RobotModel model = DefaultModel();
  SkidSteer physics(MakeSquareRoom({-5, -5}, {5, 5}), model, {0.0, 0.0, 0.3});
  Drive(physics, model, 0.5, 0.5, 1.0);
  const geometry::Pose2 pose = physics.Pose();
  const double travelled = std::hypot(pose.x, pose.y);
  EXPECT_GT(travelled, 0.2);
  EXPECT_LT(travelled, 1.0);
  // Along the start heading, no turn.
  EXPECT_NEAR(std::atan2(pose.y, pose.x), 0.3, 1e-4);
  EXPECT_NEAR(pose.yaw, 0.3, 1e-4);
  EXPECT_LT(physics.Velocity().norm(), 1e-6);
  EXPECT_LT(std::abs(physics.YawRate()), 1e-6);
  EXPECT_TRUE(physics.TakeTouches().empty());
}

// The released robot creeps ever slower under the regularised friction; stiction stops it
// for good, so that the steps of a standing robot change nothing (and are skipped).
TEST(SkidSteer, AReleasedRobotComesToRestAndStays) {
  const RobotModel model = DefaultModel();
  SkidSteer physics(MakeSquareRoom({-5, -5}, {5, 5}), model, {0.0, 0.0, 0.0});
  physics.SetDuty(0.6, 0.4);  // an arc: it both moves and turns
  for (int i = 0; i < 400; ++i) physics.Step(1.0);
  physics.SetDuty(0.0, 0.0);
  for (int i = 0; i < std::lround(3.0 / model.physics_step_s); ++i) physics.Step(1.0);
  EXPECT_EQ(physics.Velocity().norm(), 0.0);
  EXPECT_EQ(physics.YawRate(), 0.0);
  const geometry::Pose2 rest = physics.Pose();
  for (int i = 0; i < 1000; ++i) physics.Step(1.0);
  EXPECT_EQ(physics.Pose().x, rest.x);
  EXPECT_EQ(physics.Pose().y, rest.y);
  EXPECT_EQ(physics.Pose().yaw, rest.yaw);
  EXPECT_EQ(physics.MotorCurrent(), 0.0);
  // And it starts again when driven.
  physics.SetDuty(0.5, 0.5);
  for (int i = 0; i < 100; ++i) physics.Step(1.0);
  EXPECT_GT(physics.Velocity().norm(), 0.01);
}

TEST(SkidSteer, TurnInPlaceTurnsAboutTheCentre) {
  const RobotModel model = DefaultModel();
  SkidSteer physics(MakeSquareRoom({-5, -5}, {5, 5}), model, {1.0, 2.0, 0.0});
  Drive(physics, model, -0.5, 0.5, 0.5);  // left side back, right side forward: turn left
  const geometry::Pose2 pose = physics.Pose();
  EXPECT_GT(pose.yaw, 0.5);
  EXPECT_LT(pose.yaw, 3.0);
  EXPECT_NEAR(pose.x, 1.0, 1e-4);
  EXPECT_NEAR(pose.y, 2.0, 1e-4);
}

TEST(SkidSteer, ArcTurnPivotsTowardTheBrakedSide) {
  const RobotModel model = DefaultModel();
  SkidSteer physics(MakeSquareRoom({-5, -5}, {5, 5}), model, {0.0, 0.0, 0.0});
  Drive(physics, model, 0.0, 0.5, 0.5);  // arc left: right side drives, left side braked
  const geometry::Pose2 pose = physics.Pose();
  EXPECT_GT(pose.yaw, 0.3);
  EXPECT_GT(pose.x, 0.005);  // moved forward and to the left while turning
  EXPECT_GT(pose.y, 0.0);
}

TEST(SkidSteer, FasterWithAFullerBattery) {
  const RobotModel model = DefaultModel();
  double travelled[2];
  for (int k = 0; k < 2; ++k) {
    SkidSteer physics(MakeSquareRoom({-5, -5}, {5, 5}), model, {0.0, 0.0, 0.0});
    physics.SetDuty(0.5, 0.5);
    for (int i = 0; i < 500; ++i) physics.Step(k == 0 ? 1.0 : 1.2);
    travelled[k] = physics.Pose().x;
  }
  EXPECT_GT(travelled[1], travelled[0] * 1.1);
}

TEST(SkidSteer, ReportsTheWallItRunsInto) {
  const RobotModel model = DefaultModel();
  // Room 0..1 x 0..1: edge 1 runs from (1, 0) to (1, 1), the wall ahead of a robot facing +x.
  SkidSteer physics(MakeSquareRoom({0, 0}, {1, 1}), model, {0.5, 0.5, 0.0});
  physics.SetDuty(0.5, 0.5);
  std::vector<Touch> touches;
  for (int i = 0; i < 3000 && touches.empty(); ++i) {
    physics.Step(1.0);
    touches = physics.TakeTouches();
  }
  ASSERT_EQ(touches.size(), 1u);
  EXPECT_EQ(touches[0].what, "wall 1");
  EXPECT_GT(touches[0].speed_mps, 0.05);
  EXPECT_NEAR(touches[0].point.x(), 1.0, 0.003);
  // The wall holds: the chassis front stays at the wall.
  for (int i = 0; i < 500; ++i) physics.Step(1.0);
  EXPECT_LT(physics.Pose().x + model.chassis.length_m / 2, 1.003);
}

TEST(SkidSteer, ReportsBoxesByName) {
  World world = MakeSquareRoom({-2, -2}, {2, 2});
  world.boxes.push_back({"b1", {0.6, 0.0, 0.4}, {0.2, 0.3, 0.2}});
  const RobotModel model = DefaultModel();
  SkidSteer physics(world, model, {0.0, 0.0, 0.0});
  physics.SetDuty(0.5, 0.5);
  std::vector<Touch> touches;
  for (int i = 0; i < 3000 && touches.empty(); ++i) {
    physics.Step(1.0);
    touches = physics.TakeTouches();
  }
  ASSERT_FALSE(touches.empty());
  EXPECT_EQ(touches[0].what, "box b1");
}

TEST(SkidSteer, RayCastsHitWallsAndBoxesNotTheRobot) {
  World world = MakeSquareRoom({0, 0}, {2, 1});
  world.boxes.push_back({"b1", {1.5, 0.5, 0.0}, {0.2, 0.2, 0.2}});
  const RobotModel model = DefaultModel();
  SkidSteer physics(world, model, {0.5, 0.5, 0.0});
  const auto box = physics.CastRay({0.5, 0.5}, 0.0, 4.0);
  ASSERT_TRUE(box.has_value());
  EXPECT_NEAR(*box, 0.9, 1e-4);  // the box's near face at x = 1.4
  const auto wall = physics.CastRay({0.5, 0.5}, M_PI / 2, 4.0);
  ASSERT_TRUE(wall.has_value());
  EXPECT_NEAR(*wall, 0.5, 1e-4);
  EXPECT_FALSE(physics.CastRay({0.5, 0.5}, M_PI, 0.3).has_value());  // wall beyond max range
}

// skid_steer.cc takes the place of Box2D's profiling timer, which read the wall clock about ten
// times a step. A real timer would read the sleep, and a real profile the step of 120 circles
// piled on each other (thousands of contacts: well over the microsecond it resolves).
TEST(SkidSteer, Box2DsProfileTimersAreOff) {
  const b2Timer timer;
  std::this_thread::sleep_for(std::chrono::milliseconds(3));
  EXPECT_EQ(timer.GetMilliseconds(), 0.0f);

  b2World world(b2Vec2(0.0f, 0.0f));
  b2CircleShape circle;
  circle.m_radius = 1.0f;
  for (int i = 0; i < 120; ++i) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position.Set(0.01f * static_cast<float>(i % 11), 0.01f * static_cast<float>(i / 11));
    world.CreateBody(&def)->CreateFixture(&circle, 1.0f);
  }
  world.Step(0.001f, 8, 3);
  EXPECT_GT(world.GetContactCount(), 1000);
  EXPECT_EQ(world.GetProfile().step, 0.0f);
  EXPECT_EQ(world.GetProfile().solve, 0.0f);
}

}  // namespace
}  // namespace otslam::sim
