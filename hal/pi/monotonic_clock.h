// The real robot's clock: CLOCK_MONOTONIC (never jumps with NTP), counted from when the backend
// started. Waits sleep in short slices and spin for the last fraction of a millisecond, so that
// the microsecond timing of servo pulses and shift-register edges is kept while long motion
// waits cost no CPU.
#pragma once

#include <chrono>

#include "hal/clock.h"

namespace otslam::pi {

class MonotonicClock : public hal::Clock {
 public:
  MonotonicClock();

  hal::Timestamp Now() const override;
  hal::Status WaitUntil(hal::Timestamp t) override;

  // A raw CLOCK_MONOTONIC reading (kernel edge-event and camera timestamps) on this clock.
  hal::Timestamp FromMonotonic(std::chrono::nanoseconds monotonic) const {
    return monotonic - origin_;
  }
  static std::chrono::nanoseconds ReadMonotonic();

 private:
  std::chrono::nanoseconds origin_;
};

}  // namespace otslam::pi
