// The Pi's GPIO as the drivers see it: set an output line, read an input line, wait for the
// next edge on an input line. Kept this small so that the motor, servo and ultrasonic logic can
// be tested against a recording fake (fake_gpio.h) with no kernel device; the real thing is
// gpiod_lines.h. Lines are named by their offset on the chip (the BCM number on a Pi) and carry
// logical levels: polarity (active-low) is applied by the implementation, from the config.
#pragma once

#include <optional>

#include "hal/clock.h"
#include "hal/status.h"

namespace otslam::pi {

struct EdgeEvent {
  bool rising = false;
  // When the kernel saw the edge, on the robot clock (hal::Clock's timebase). The kernel stamps
  // edges with CLOCK_MONOTONIC (v1 API, kernels >= 5.7), which is what MonotonicClock runs on.
  hal::Timestamp stamp{};
};

class Gpio {
 public:
  virtual ~Gpio() = default;
  // Implementations are safe to call from several threads (the watchdog stops the motors from
  // its own thread, the software PWM toggles enable lines from another).
  virtual hal::Status Write(int line, bool value) = 0;
  virtual hal::Result<bool> Read(int line) = 0;
  // The next edge on `line` (requested for edge events) within `timeout`; empty on timeout.
  virtual hal::Result<std::optional<EdgeEvent>> WaitEdge(int line, hal::Duration timeout) = 0;
};

}  // namespace otslam::pi
