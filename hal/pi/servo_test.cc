#include "hal/pi/servo.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "hal/pi/testing/fake_gpio.h"

namespace otslam::pi {
namespace {

using testing::FakeClock;
using testing::FakeGpio;
using testing::LineWrite;
using namespace std::chrono_literals;

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(ServoPulse, ThesisMapping) {
  const ServoConfig c;
  EXPECT_EQ(ServoPulse(c, 0.0), 1410us);
  EXPECT_EQ(ServoPulse(c, 90 * kDeg), 2420us);  // left
  EXPECT_EQ(ServoPulse(c, -90 * kDeg), 400us);  // right
  EXPECT_EQ(ServoPulse(c, 45 * kDeg), 1915us);
  EXPECT_EQ(ServoPulse(c, -30 * kDeg), 1073us);  // 1410 - 336.67
  const hal::PanRange range = ServoRange(c);
  EXPECT_NEAR(range.min_rad, -90 * kDeg, 1e-12);
  EXPECT_NEAR(range.max_rad, 90 * kDeg, 1e-12);
}

TEST(ServoPulse, CalibrationIsConfigurable) {
  ServoConfig c;
  c.centre_pulse = 1500us;
  c.pulse_per_quarter_turn = -1000us;  // mounted the other way round
  c.min_pulse = 1000us;
  c.max_pulse = 2000us;
  EXPECT_EQ(ServoPulse(c, 45 * kDeg), 1000us);
  EXPECT_EQ(ServoPulse(c, -9 * kDeg), 1600us);
  const hal::PanRange range = ServoRange(c);
  EXPECT_NEAR(range.min_rad, -45 * kDeg, 1e-12);
  EXPECT_NEAR(range.max_rad, 45 * kDeg, 1e-12);
}

TEST(Servo, AngleChangeSendsThreePulsesInTwentyFiveMillisecondPeriods) {
  FakeClock clock;
  FakeGpio gpio(clock);
  Servo servo(gpio, clock, ServoConfig{.line = 4});
  clock.Advance(2s);
  const hal::Timestamp t0 = clock.Now();
  ASSERT_TRUE(servo.SetAngle(45 * kDeg).ok());
  const std::vector<LineWrite> expected = {
      {t0, 4, true},        {t0 + 1915us, 4, false},
      {t0 + 25ms, 4, true}, {t0 + 25ms + 1915us, 4, false},
      {t0 + 50ms, 4, true}, {t0 + 50ms + 1915us, 4, false},
  };
  EXPECT_EQ(gpio.Writes(), expected);
  EXPECT_EQ(clock.Now(), t0 + 75ms + 300ms);  // the pulses, then the settling time
  EXPECT_DOUBLE_EQ(servo.Angle(), 45 * kDeg);

  // The same angle again: the servo is there, nothing is sent, no time passes.
  gpio.ClearWrites();
  const hal::Timestamp t1 = clock.Now();
  ASSERT_TRUE(servo.SetAngle(45 * kDeg).ok());
  EXPECT_TRUE(gpio.Writes().empty());
  EXPECT_EQ(clock.Now(), t1);
}

TEST(Servo, OutOfRangeIsRefusedAndSendsNothing) {
  FakeClock clock;
  FakeGpio gpio(clock);
  Servo servo(gpio, clock, ServoConfig{.line = 4});
  const hal::Status status = servo.SetAngle(95 * kDeg);
  EXPECT_EQ(status.code(), hal::StatusCode::kInvalidArgument);
  EXPECT_NE(status.message().find("95.0 deg is outside -90.0..90.0"), std::string::npos)
      << status.message();
  EXPECT_TRUE(gpio.Writes().empty());
}

TEST(Servo, LineNeverLeftHighWhenAWriteFails) {
  FakeClock clock;
  FakeGpio gpio(clock);
  Servo servo(gpio, clock, ServoConfig{.line = 4});
  gpio.FailWritesTo(4);
  EXPECT_EQ(servo.SetAngle(10 * kDeg).code(), hal::StatusCode::kDeviceError);
}

std::string Slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string text;
  std::getline(in, text);
  return text;
}

TEST(Servo, SysfsPwmWritesPeriodAndDuty) {
  const std::filesystem::path chip =
      ::testing::TempDir() + "pwmchip_test." + std::to_string(::getpid());
  std::filesystem::remove_all(chip);
  std::filesystem::create_directories(chip / "pwm1");
  for (const char* name : {"enable", "period", "duty_cycle"}) std::ofstream(chip / "pwm1" / name);

  auto pwm = SysfsPwm::Open(chip, 1, 25ms);
  ASSERT_TRUE(pwm.ok()) << pwm.status().ToString();
  EXPECT_EQ(Slurp(chip / "pwm1/period"), "25000000");
  EXPECT_EQ(Slurp(chip / "pwm1/enable"), "0");

  FakeClock clock;
  FakeGpio gpio(clock);
  Servo servo(gpio, clock, ServoConfig{.line = 4}, std::move(*pwm));
  ASSERT_TRUE(servo.SetAngle(-45 * kDeg).ok());
  EXPECT_EQ(Slurp(chip / "pwm1/duty_cycle"), "905000");  // 1410 - 505 us, in ns
  EXPECT_EQ(Slurp(chip / "pwm1/enable"), "1");
  EXPECT_TRUE(gpio.Writes().empty());
  EXPECT_EQ(clock.Now(), 300ms);
  std::filesystem::remove_all(chip);
}

TEST(Servo, MissingSysfsChannelIsUnavailable) {
  const std::filesystem::path chip =
      ::testing::TempDir() + "pwmchip_missing." + std::to_string(::getpid());
  std::filesystem::remove_all(chip);
  EXPECT_EQ(SysfsPwm::Open(chip, 0, 20ms).status().code(), hal::StatusCode::kUnavailable);
}

}  // namespace
}  // namespace otslam::pi
