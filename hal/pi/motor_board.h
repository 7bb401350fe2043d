// The K0073 motor board: the directions of all four motors are one byte held in a 74HC595
// shift register (latch, clock, data lines), their speeds are four enable lines. Which bits
// drive which motor is configuration (DriveConfig::motors); the K0073's layout gives the
// vendor's bytes (forward 0x39, backward 0xC6, turn left 0x95, turn right 0x6A, arc left
// 0x11, arc right 0x28, stop 0x00).
#pragma once

#include <cstdint>
#include <mutex>

#include "hal/drive.h"
#include "hal/pi/gpio.h"
#include "hal/pi/monotonic_clock.h"
#include "hal/pi/pi_config.h"
#include "hal/pi/software_pwm.h"

namespace otslam::pi {

// Direction of one side: +1 forward, -1 backward, 0 released.
uint8_t DirectionByte(const DriveConfig& config, int left, int right);

// The byte and the per-side duties of a timed primitive at duty `duty` (kStop: 0x00 and 0).
struct MotorCommand {
  uint8_t direction = 0;
  double left_duty = 0.0;
  double right_duty = 0.0;
};
MotorCommand CommandFor(const DriveConfig& config, hal::Motion motion, double duty);

class MotorBoard {
 public:
  // `clock` times the register edges; the PWM runs on its own monotonic clock.
  MotorBoard(Gpio& gpio, hal::Clock& clock, DriveConfig config);
  ~MotorBoard();  // stops the motors

  // Shifts the direction byte in, then sets the enable lines to the duties (in [0, 1]). On a
  // write error it tries to stop and returns the error.
  hal::Status Apply(const MotorCommand& command);
  // Releases all motors (byte 0x00) and drives every enable line low. Safe from any thread.
  hal::Status Stop();

 private:
  hal::Status ApplyLocked(const MotorCommand& command);
  hal::Status ShiftOut(uint8_t byte);

  Gpio& gpio_;
  hal::Clock& clock_;
  const DriveConfig config_;
  MonotonicClock pwm_clock_;
  SoftwarePwm pwm_;
  std::recursive_mutex mutex_;
};

}  // namespace otslam::pi
