// The robot's clock. Time is a duration since the backend started. On the simulator time
// advances only inside the waits below (physics runs there, ArduPilot SITL style), so the core
// must never read the wall clock: every delay it needs goes through WaitFor/WaitUntil.
#pragma once

#include <chrono>

#include "hal/status.h"

namespace otslam::hal {

using Duration = std::chrono::nanoseconds;
using Timestamp = std::chrono::nanoseconds;  // since the backend started

// Convenience for the thesis's "run for t seconds" arithmetic.
constexpr Duration Seconds(double s) {
  return std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s));
}
constexpr double ToSeconds(Duration d) { return std::chrono::duration<double>(d).count(); }

class Clock {
 public:
  virtual ~Clock() = default;
  virtual Timestamp Now() const = 0;
  // Returns once Now() >= t. A time in the past returns at once.
  virtual Status WaitUntil(Timestamp t) = 0;
  Status WaitFor(Duration d) { return WaitUntil(Now() + d); }
};

}  // namespace otslam::hal
