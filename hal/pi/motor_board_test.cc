#include "hal/pi/motor_board.h"

#include <gtest/gtest.h>

#include <thread>

#include "hal/pi/testing/fake_gpio.h"

namespace otslam::pi {
namespace {

using testing::FakeClock;
using testing::FakeGpio;
using testing::LineWrite;
using namespace std::chrono_literals;

constexpr int kLatch = 21, kClock = 20, kData = 16;
const std::set<int> kEnableLines = {5, 6, 13, 19};

std::vector<uint8_t> Latched(const std::vector<LineWrite>& writes) {
  std::vector<std::string> errors;
  auto bytes = testing::LatchedBytes(writes, {}, &errors);
  EXPECT_TRUE(errors.empty()) << errors.front();
  return bytes;
}

DriveConfig FullSpeed() {
  DriveConfig config;
  config.duty = 1.0;  // enables written once: no PWM thread, so the record is exact
  return config;
}

TEST(MotorBoard, VendorBytesFollowFromTheBitLayout) {
  const DriveConfig c;
  EXPECT_EQ(CommandFor(c, hal::Motion::kForward, 1).direction, 0x39);
  EXPECT_EQ(CommandFor(c, hal::Motion::kBackward, 1).direction, 0xC6);
  EXPECT_EQ(CommandFor(c, hal::Motion::kTurnLeft, 1).direction, 0x95);
  EXPECT_EQ(CommandFor(c, hal::Motion::kTurnRight, 1).direction, 0x6A);
  EXPECT_EQ(CommandFor(c, hal::Motion::kArcLeft, 1).direction, 0x11);
  EXPECT_EQ(CommandFor(c, hal::Motion::kArcRight, 1).direction, 0x28);
  EXPECT_EQ(CommandFor(c, hal::Motion::kStop, 1).direction, 0x00);
  // Arcs release one side and give it no power.
  EXPECT_EQ(CommandFor(c, hal::Motion::kArcLeft, 0.7).left_duty, 0.0);
  EXPECT_EQ(CommandFor(c, hal::Motion::kArcLeft, 0.7).right_duty, 0.7);
}

TEST(MotorBoard, ForwardShiftsExactlyTheseEdges) {
  FakeClock clock;
  FakeGpio gpio(clock);
  MotorBoard board(gpio, clock, FullSpeed());
  ASSERT_TRUE(board.Apply(CommandFor(FullSpeed(), hal::Motion::kForward, 1.0)).ok());
  // 0x39 = 0b00111001, MSB first; one microsecond between edges.
  std::vector<std::pair<int, bool>> expected = {{kLatch, false}};
  for (bool bit : {false, false, true, true, true, false, false, true}) {
    expected.insert(expected.end(), {{kClock, false}, {kData, bit}, {kClock, true}});
  }
  expected.push_back({kLatch, true});
  for (int line : {5, 6, 13, 19}) expected.push_back({line, true});
  const std::vector<LineWrite> writes = gpio.Writes();
  ASSERT_EQ(writes.size(), expected.size());
  for (size_t i = 0; i < writes.size(); ++i) {
    EXPECT_EQ(writes[i].line, expected[i].first) << i;
    EXPECT_EQ(writes[i].value, expected[i].second) << i;
    EXPECT_EQ(writes[i].t, std::chrono::microseconds(std::min<size_t>(i, 26))) << i;
  }
}

TEST(MotorBoard, StopReleasesAndDropsEveryEnable) {
  FakeClock clock;
  FakeGpio gpio(clock);
  MotorBoard board(gpio, clock, FullSpeed());
  ASSERT_TRUE(board.Apply(CommandFor(FullSpeed(), hal::Motion::kBackward, 1.0)).ok());
  gpio.ClearWrites();
  ASSERT_TRUE(board.Stop().ok());
  const auto writes = gpio.Writes();
  EXPECT_EQ(Latched(writes), std::vector<uint8_t>{0x00});
  std::set<int> lowered;
  for (const auto& w : gpio.WritesTo(kEnableLines)) {
    EXPECT_FALSE(w.value);
    lowered.insert(w.line);
  }
  EXPECT_EQ(lowered, kEnableLines);
}

TEST(MotorBoard, DestructorStops) {
  FakeClock clock;
  FakeGpio gpio(clock);
  {
    MotorBoard board(gpio, clock, FullSpeed());
    ASSERT_TRUE(board.Apply(CommandFor(FullSpeed(), hal::Motion::kForward, 1.0)).ok());
  }
  EXPECT_EQ(Latched(gpio.Writes()), (std::vector<uint8_t>{0x39, 0x00}));
  EXPECT_FALSE(gpio.Writes().back().value);
}

TEST(MotorBoard, WriteErrorStopsAndIsReported) {
  FakeClock clock;
  FakeGpio gpio(clock);
  MotorBoard board(gpio, clock, FullSpeed());
  gpio.FailWritesTo(13);
  const hal::Status status = board.Apply(CommandFor(FullSpeed(), hal::Motion::kForward, 1.0));
  EXPECT_EQ(status.code(), hal::StatusCode::kDeviceError);
  EXPECT_EQ(Latched(gpio.Writes()), (std::vector<uint8_t>{0x39, 0x00}));
}

TEST(SoftwarePwm, OnePeriodRaisesAllAndDropsEachAtItsDuty) {
  FakeClock clock;
  FakeGpio gpio(clock);
  clock.Advance(1s);
  const hal::Timestamp start = clock.Now();
  ASSERT_TRUE(
      RunPwmPeriod(gpio, clock, {{5, 0.75}, {6, 0.25}, {13, 1.0}, {19, 0.0}}, 10ms, start).ok());
  const std::vector<LineWrite> expected = {
      {start, 5, true},           {start, 6, true},           {start, 13, true},
      {start + 2500us, 6, false}, {start + 7500us, 5, false},
  };
  EXPECT_EQ(gpio.Writes(), expected);
  EXPECT_EQ(clock.Now(), start + 10ms);
}

TEST(SoftwarePwm, FractionalDutyRunsUntilStopAndNothingAfter) {
  FakeClock clock;
  FakeGpio gpio(clock);
  MotorBoard board(gpio, clock, DriveConfig{});  // real-time PWM thread at 100 Hz
  ASSERT_TRUE(board.Apply({0x39, 0.5, 0.5}).ok());
  // Wait (real time, generously) for a few periods of edges on an enable line.
  for (int i = 0; i < 400 && gpio.WritesTo({5}).size() < 6; ++i) {
    std::this_thread::sleep_for(5ms);
  }
  const auto edges = gpio.WritesTo({5});
  ASSERT_GE(edges.size(), 6u);
  for (size_t i = 1; i < edges.size(); ++i) EXPECT_NE(edges[i].value, edges[i - 1].value) << i;
  ASSERT_TRUE(board.Stop().ok());
  const size_t after_stop = gpio.Writes().size();
  EXPECT_FALSE(gpio.WritesTo({5}).back().value);
  std::this_thread::sleep_for(30ms);
  EXPECT_EQ(gpio.Writes().size(), after_stop);
}

}  // namespace
}  // namespace otslam::pi
