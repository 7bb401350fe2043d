#include "hal/pi/ultrasonic.h"

#include <gtest/gtest.h>

#include "hal/pi/testing/fake_gpio.h"

namespace otslam::pi {
namespace {

using testing::FakeClock;
using testing::FakeGpio;
using testing::LineWrite;
using namespace std::chrono_literals;

constexpr int kTrigger = 26, kEcho = 23;

// A sensor in front of the fake: each trigger's falling edge is answered, after `delay`, by an
// echo pulse of the next scripted length (empty: no echo).
struct Sensor {
  Sensor() : gpio(clock) {
    gpio.OnWrite([this](const LineWrite& w) {
      if (w.line != kTrigger || w.value || next >= echoes.size()) return;
      const std::optional<hal::Duration> echo = echoes[next++];
      if (!echo) return;
      gpio.PushEdge(kEcho, {true, w.t + delay});
      gpio.PushEdge(kEcho, {false, w.t + delay + *echo});
    });
  }
  FakeClock clock;
  FakeGpio gpio;
  std::vector<std::optional<hal::Duration>> echoes;
  size_t next = 0;
  hal::Duration delay = 450us;
};

TEST(EchoDistance, VendorArithmetic) {
  EXPECT_DOUBLE_EQ(EchoDistance(1000us, 0.017), 0.17);  // 1000 us * 0.017 cm/us = 17 cm
  EXPECT_DOUBLE_EQ(EchoDistance(1765us, 0.017), 0.30005);
}

TEST(MedianDistance, NoEchoCountsAsFarthest) {
  EXPECT_EQ(MedianDistance({0.3, 0.1, 0.2}), 0.2);
  EXPECT_EQ(MedianDistance({0.3, std::nullopt, 0.2}), 0.3);
  EXPECT_EQ(MedianDistance({std::nullopt, 0.2, std::nullopt}), std::nullopt);
  EXPECT_EQ(MedianDistance({}), std::nullopt);
}

TEST(Ultrasonic, TriggerPulseAndMedianOfThreeEchoes) {
  Sensor s;
  s.echoes = {1000us, 5000us, 1200us};
  Ultrasonic sensor(s.gpio, s.clock, UltrasonicConfig{});
  auto reading = sensor.Measure();
  ASSERT_TRUE(reading.ok()) << reading.status().ToString();
  ASSERT_TRUE(reading->distance_m.has_value());
  EXPECT_DOUBLE_EQ(*reading->distance_m, 0.204);  // the median, 1200 us
  EXPECT_EQ(reading->stamp, 0us);
  // Three 10 us trigger pulses, each started 60 ms after the previous echo ended.
  const hal::Timestamp t1 = 10us + 450us + 1000us + 60ms;
  const hal::Timestamp t2 = t1 + 10us + 450us + 5000us + 60ms;
  const std::vector<LineWrite> expected = {
      {0us, kTrigger, true},        {10us, kTrigger, false}, {t1, kTrigger, true},
      {t1 + 10us, kTrigger, false}, {t2, kTrigger, true},    {t2 + 10us, kTrigger, false},
  };
  EXPECT_EQ(s.gpio.Writes(), expected);
  EXPECT_EQ(s.clock.Now(), t2 + 10us + 450us + 1200us);
}

TEST(Ultrasonic, NoEchoTimesOut) {
  Sensor s;
  s.echoes = {std::nullopt, std::nullopt, 2000us};
  Ultrasonic sensor(s.gpio, s.clock, UltrasonicConfig{});
  auto reading = sensor.Measure();
  ASSERT_TRUE(reading.ok());
  EXPECT_FALSE(reading->distance_m.has_value());
  // Each lost echo costs the trigger and the 10 ms start timeout.
  EXPECT_EQ(s.gpio.Writes().at(2).t, 10us + 10ms + 60ms);
}

TEST(Ultrasonic, EchoLongerThanTheRangeIsNone) {
  Sensor s;
  s.echoes = {30ms};  // 510 cm > 4 m
  Ultrasonic sensor(s.gpio, s.clock, UltrasonicConfig{});
  auto once = sensor.MeasureOnce();
  ASSERT_TRUE(once.ok());
  EXPECT_FALSE(once->has_value());
  // It gave up when the longest echo in range (4 m = 23529.41 us) was over.
  EXPECT_EQ(s.clock.Now(), 10us + 450us + 23529411ns);
}

TEST(Ultrasonic, EdgesFromBeforeTheTriggerAreIgnored) {
  Sensor s;
  s.clock.Advance(1s);
  // The end of an earlier echo, and a stray pulse, both before this trigger.
  s.gpio.PushEdge(kEcho, {false, 500ms});
  s.gpio.PushEdge(kEcho, {true, 600ms});
  s.gpio.PushEdge(kEcho, {false, 700ms});
  s.echoes = {2000us};
  Ultrasonic sensor(s.gpio, s.clock, UltrasonicConfig{});
  auto once = sensor.MeasureOnce();
  ASSERT_TRUE(once.ok());
  ASSERT_TRUE(once->has_value());
  EXPECT_DOUBLE_EQ(**once, 0.34);
}

}  // namespace
}  // namespace otslam::pi
