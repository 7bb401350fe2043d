// The HC-SR04-style range sensor on the K0073: a 10 us trigger pulse, then the echo line is
// high for the sound's round trip. The round trip is timed from the kernel's edge-event
// timestamps (not from when this process got around to reading the line), converted with the
// vendor's cm = echo_us * 0.017, and the median of three readings is reported.
#pragma once

#include <optional>
#include <vector>

#include "hal/pi/gpio.h"
#include "hal/pi/pi_config.h"
#include "hal/range.h"

namespace otslam::pi {

// Metres for an echo pulse of `echo` at `cm_per_echo_us`.
double EchoDistance(hal::Duration echo, double cm_per_echo_us);
// The median, with "no echo" counting as farther than any echo: so one lost echo of three
// still gives a distance, two give none.
std::optional<double> MedianDistance(std::vector<std::optional<double>> readings);

class Ultrasonic : public hal::RangeSensor {
 public:
  Ultrasonic(Gpio& gpio, hal::Clock& clock, UltrasonicConfig config);
  hal::Result<hal::RangeReading> Measure() override;
  // One trigger and echo; empty when no echo came or it was longer than max_range_m.
  hal::Result<std::optional<double>> MeasureOnce();

 private:
  // The next edge of the given direction at or after `not_before`, by `deadline`.
  hal::Result<std::optional<EdgeEvent>> NextEdge(bool rising, hal::Timestamp not_before,
                                                 hal::Timestamp deadline);

  Gpio& gpio_;
  hal::Clock& clock_;
  const UltrasonicConfig config_;
};

}  // namespace otslam::pi
