#include "hal/pi/servo.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <thread>

namespace otslam::pi {
namespace {

constexpr double kQuarterTurn = std::numbers::pi / 2.0;
constexpr double kDegree = std::numbers::pi / 180.0;

double Micros(hal::Duration d) { return hal::ToSeconds(d) * 1e6; }

hal::Status WriteSysfs(const std::filesystem::path& file, long long value) {
  std::ofstream out(file);
  out << value << '\n';
  out.flush();
  if (!out) {
    return hal::Status(hal::StatusCode::kDeviceError, "cannot write " + file.string());
  }
  return {};
}

}  // namespace

hal::PanRange ServoRange(const ServoConfig& c) {
  const double slope = Micros(c.pulse_per_quarter_turn) / kQuarterTurn;  // us per rad
  const double a = (Micros(c.min_pulse) - Micros(c.centre_pulse)) / slope;
  const double b = (Micros(c.max_pulse) - Micros(c.centre_pulse)) / slope;
  return {std::min(a, b), std::max(a, b)};
}

hal::Duration ServoPulse(const ServoConfig& c, double angle_rad) {
  const double us =
      Micros(c.centre_pulse) + angle_rad / kQuarterTurn * Micros(c.pulse_per_quarter_turn);
  const auto width = std::chrono::microseconds(std::lround(us));
  return std::clamp<hal::Duration>(width, c.min_pulse, c.max_pulse);
}

hal::Result<SysfsPwm> SysfsPwm::Open(const std::filesystem::path& chip, int channel,
                                     hal::Duration period) {
  const std::filesystem::path dir = chip / ("pwm" + std::to_string(channel));
  std::error_code error;
  if (!std::filesystem::is_directory(chip, error)) {
    return hal::Status(hal::StatusCode::kUnavailable,
                       "no PWM chip " + chip.string() + " (is the pwm overlay loaded?)");
  }
  if (!std::filesystem::exists(dir, error)) {
    if (hal::Status s = WriteSysfs(chip / "export", channel); !s.ok()) return s;
    // udev creates the channel's files a moment after the export.
    for (int i = 0; i < 100 && !std::filesystem::exists(dir / "enable", error); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  if (!std::filesystem::exists(dir / "enable", error)) {
    return hal::Status(hal::StatusCode::kUnavailable, "no PWM channel at " + dir.string());
  }
  if (hal::Status s = WriteSysfs(dir / "enable", 0); !s.ok()) return s;
  if (hal::Status s = WriteSysfs(dir / "duty_cycle", 0); !s.ok()) return s;
  if (hal::Status s = WriteSysfs(dir / "period", period.count()); !s.ok()) return s;
  return SysfsPwm(dir);
}

hal::Status SysfsPwm::SetPulse(hal::Duration width) {
  if (hal::Status s = WriteSysfs(dir_ / "duty_cycle", width.count()); !s.ok()) return s;
  return WriteSysfs(dir_ / "enable", 1);
}

Servo::Servo(Gpio& gpio, hal::Clock& clock, ServoConfig config, std::optional<SysfsPwm> pwm)
    : gpio_(gpio), clock_(clock), config_(std::move(config)), pwm_(std::move(pwm)) {}

hal::Status Servo::SetAngle(double angle_rad) {
  const hal::PanRange range = Range();
  // A little slack for the rounding of degrees given at the edges of the range.
  constexpr double kSlack = 1e-9;
  if (!(angle_rad >= range.min_rad - kSlack && angle_rad <= range.max_rad + kSlack)) {
    char text[96];
    std::snprintf(text, sizeof text, "servo angle %.1f deg is outside %.1f..%.1f deg",
                  angle_rad / kDegree, range.min_rad / kDegree, range.max_rad / kDegree);
    return hal::Status(hal::StatusCode::kInvalidArgument, text);
  }
  const hal::Duration width = ServoPulse(config_, angle_rad);
  angle_rad_ = angle_rad;
  if (last_pulse_ == width) return {};  // the servo is there already: no pulses (vendor)
  last_pulse_.reset();                  // unknown until the pulses are out
  hal::Status sent = pwm_ ? pwm_->SetPulse(width) : SendPulses(width);
  if (!sent.ok()) return sent;
  last_pulse_ = width;
  return clock_.WaitFor(config_.settle);
}

hal::Status Servo::SendPulses(hal::Duration width) {
  hal::Timestamp start = clock_.Now();
  for (int i = 0; i < config_.pulses; ++i, start += config_.period) {
    hal::Status s = gpio_.Write(config_.line, true);
    if (s.ok()) s = clock_.WaitUntil(start + width);
    hal::Status low = gpio_.Write(config_.line, false);  // never leave the line high
    if (s.ok()) s = low;
    if (s.ok()) s = clock_.WaitUntil(start + config_.period);
    if (!s.ok()) return s;
  }
  return {};
}

}  // namespace otslam::pi
