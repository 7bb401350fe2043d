#include "hal/pi/ultrasonic.h"

#include <algorithm>

namespace otslam::pi {

double EchoDistance(hal::Duration echo, double cm_per_echo_us) {
  return hal::ToSeconds(echo) * 1e6 * cm_per_echo_us / 100.0;
}

std::optional<double> MedianDistance(std::vector<std::optional<double>> readings) {
  if (readings.empty()) return std::nullopt;
  std::sort(readings.begin(), readings.end(),
            [](const std::optional<double>& a, const std::optional<double>& b) {
              return a.has_value() && (!b.has_value() || *a < *b);
            });
  return readings[readings.size() / 2];
}

Ultrasonic::Ultrasonic(Gpio& gpio, hal::Clock& clock, UltrasonicConfig config)
    : gpio_(gpio), clock_(clock), config_(std::move(config)) {}

hal::Result<hal::RangeReading> Ultrasonic::Measure() {
  hal::RangeReading reading;
  reading.stamp = clock_.Now();
  std::vector<std::optional<double>> readings;
  for (int i = 0; i < config_.readings; ++i) {
    if (i > 0) {
      if (hal::Status s = clock_.WaitFor(config_.gap); !s.ok()) return s;
    }
    auto once = MeasureOnce();
    if (!once.ok()) return once.status();
    readings.push_back(*once);
  }
  reading.distance_m = MedianDistance(std::move(readings));
  return reading;
}

hal::Result<std::optional<double>> Ultrasonic::MeasureOnce() {
  const int trigger = config_.trigger_line;
  const hal::Timestamp trigger_start = clock_.Now();
  hal::Status s = gpio_.Write(trigger, true);
  if (s.ok()) s = clock_.WaitFor(config_.trigger_pulse);
  hal::Status low = gpio_.Write(trigger, false);
  if (!s.ok()) return s;
  if (!low.ok()) return low;

  // Edges before this trigger (a late end of an earlier, timed-out echo) are skipped.
  auto rise = NextEdge(true, trigger_start, clock_.Now() + config_.echo_start_timeout);
  if (!rise.ok()) return rise.status();
  if (!rise->has_value()) return std::optional<double>();
  const hal::Duration longest =
      hal::Seconds(config_.max_range_m * 100.0 / config_.cm_per_echo_us * 1e-6);
  auto fall = NextEdge(false, (*rise)->stamp, (*rise)->stamp + longest);
  if (!fall.ok()) return fall.status();
  if (!fall->has_value()) return std::optional<double>();
  return std::optional<double>(
      EchoDistance((*fall)->stamp - (*rise)->stamp, config_.cm_per_echo_us));
}

hal::Result<std::optional<EdgeEvent>> Ultrasonic::NextEdge(bool rising, hal::Timestamp not_before,
                                                           hal::Timestamp deadline) {
  for (;;) {
    const hal::Duration left = std::max(deadline - clock_.Now(), hal::Duration::zero());
    auto event = gpio_.WaitEdge(config_.echo_line, left);
    if (!event.ok() || !event->has_value()) return event;
    const EdgeEvent& e = **event;
    if (e.stamp > deadline) return std::optional<EdgeEvent>();
    if (e.rising == rising && e.stamp >= not_before) return event;
  }
}

}  // namespace otslam::pi
