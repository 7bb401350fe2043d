// The ultrasonic range sensor, looking forward from the robot.
#pragma once

#include <optional>

#include "hal/clock.h"

namespace otslam::hal {

struct RangeReading {
  std::optional<double> distance_m;  // empty: no echo (nothing in range, or the echo was lost)
  Timestamp stamp{};
};

class RangeSensor {
 public:
  virtual ~RangeSensor() = default;
  // Blocking; costs robot time (the echo's flight and the backend's median of readings).
  virtual Result<RangeReading> Measure() = 0;
};

}  // namespace otslam::hal
