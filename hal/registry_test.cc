#include "hal/registry.h"

#include <gtest/gtest.h>

namespace otslam::hal {
namespace {

// The smallest robot that satisfies the interface, to exercise the registry alone.
class StillRobot : public Robot, Clock, Drive, PanServo, Camera, RangeSensor {
 public:
  std::string BackendName() const override { return "still"; }
  Clock& clock() override { return *this; }
  Drive& drive() override { return *this; }
  PanServo& pan() override { return *this; }
  Camera& camera() override { return *this; }
  RangeSensor& range() override { return *this; }

  Timestamp Now() const override { return now_; }
  Status WaitUntil(Timestamp t) override {
    now_ = std::max(now_, t);
    return {};
  }
  Status Run(Motion, Duration d) override { return WaitFor(d); }
  Status SetWheelDuty(double, double) override { return {}; }
  Status Stop() override { return {}; }
  Status SetAngle(double) override { return {}; }
  double Angle() const override { return 0.0; }
  PanRange Range() const override { return {}; }
  Result<Photo> Capture() override { return Status(StatusCode::kUnavailable, "no camera"); }
  Result<RangeReading> Measure() override { return RangeReading{}; }

 private:
  Timestamp now_{};
};

TEST(BackendRegistry, OpensRegisteredBackendWithItsOptions) {
  BackendRegistry registry;
  std::filesystem::path seen;
  registry.Register("still", "a robot that never moves", [&](const BackendOptions& options) {
    seen = options.config;
    return Result<std::unique_ptr<Robot>>(std::make_unique<StillRobot>());
  });
  auto robot = registry.Open("still", {.config = "robot.yaml", .settings = {}});
  ASSERT_TRUE(robot.ok()) << robot.status().ToString();
  EXPECT_EQ((*robot)->BackendName(), "still");
  EXPECT_EQ(seen, "robot.yaml");
  ASSERT_TRUE((*robot)->drive().Run(Motion::kForward, Seconds(0.5)).ok());
  EXPECT_EQ((*robot)->clock().Now(), Seconds(0.5));
}

TEST(BackendRegistry, UnknownNameListsKnownBackends) {
  BackendRegistry registry;
  registry.Register("still", "", [](const BackendOptions&) {
    return Result<std::unique_ptr<Robot>>(std::make_unique<StillRobot>());
  });
  auto robot = registry.Open("pi", {});
  ASSERT_FALSE(robot.ok());
  EXPECT_EQ(robot.status().code(), StatusCode::kUnavailable);
  EXPECT_NE(robot.status().message().find("this build has: still"), std::string::npos);
}

TEST(Clock, SecondsRoundTrip) {
  EXPECT_EQ(Seconds(0.1), std::chrono::milliseconds(100));
  EXPECT_DOUBLE_EQ(ToSeconds(Seconds(0.25)), 0.25);
}

}  // namespace
}  // namespace otslam::hal
