// The K0073's camera servos (pan, and tilt). The pulse width for an angle follows the thesis's
// calibration (eq. 3.15: 400..2420 us, centre 1410 us, +-1010 us per 90 degrees, positive =
// left), held in ServoConfig so another servo can be calibrated without code. The pulses are
// bit-banged like the vendor does (a short burst when the angle changes; a hobby servo holds
// its position between bursts) or, when the kernel offers a PWM channel on the pin
// (/sys/class/pwm, the pwm-gpio overlay), written there once and kept by the kernel.
#pragma once

#include <filesystem>
#include <optional>

#include "hal/pan_servo.h"
#include "hal/pi/gpio.h"
#include "hal/pi/pi_config.h"

namespace otslam::pi {

// Angles whose pulse stays within [min_pulse, max_pulse].
hal::PanRange ServoRange(const ServoConfig& config);
// The pulse width for `angle_rad` (assumed within ServoRange), rounded to the microsecond.
hal::Duration ServoPulse(const ServoConfig& config, double angle_rad);

// A PWM channel of the kernel's sysfs interface: <chip>/pwmN/{period,duty_cycle,enable}.
class SysfsPwm {
 public:
  // Exports the channel if needed and sets the period with the output disabled.
  static hal::Result<SysfsPwm> Open(const std::filesystem::path& chip, int channel,
                                    hal::Duration period);
  hal::Status SetPulse(hal::Duration width);  // enables the output

 private:
  explicit SysfsPwm(std::filesystem::path dir) : dir_(std::move(dir)) {}
  std::filesystem::path dir_;
};

class Servo : public hal::PanServo {
 public:
  // Bit-banged on `config.line` of `gpio`, or through `pwm` when given.
  Servo(Gpio& gpio, hal::Clock& clock, ServoConfig config, std::optional<SysfsPwm> pwm = {});

  hal::Status SetAngle(double angle_rad) override;
  double Angle() const override { return angle_rad_; }
  hal::PanRange Range() const override { return ServoRange(config_); }

 private:
  hal::Status SendPulses(hal::Duration width);

  Gpio& gpio_;
  hal::Clock& clock_;
  const ServoConfig config_;
  std::optional<SysfsPwm> pwm_;
  std::optional<hal::Duration> last_pulse_;  // empty until the first command
  double angle_rad_ = 0.0;
};

}  // namespace otslam::pi
