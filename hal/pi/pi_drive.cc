#include "hal/pi/pi_drive.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace otslam::pi {
namespace {

std::string SecondsText(hal::Duration d) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f s", hal::ToSeconds(d));
  return text;
}

}  // namespace

PiDrive::PiDrive(MotorBoard& board, hal::Clock& clock, Watchdog& watchdog, DriveConfig config,
                 const std::atomic<bool>& stop_requested)
    : board_(board),
      clock_(clock),
      watchdog_(watchdog),
      config_(std::move(config)),
      stop_requested_(stop_requested) {}

hal::Status PiDrive::Refuse(hal::StatusCode code, const std::string& why) {
  (void)Stop();
  return hal::Status(code, why);
}

hal::Status PiDrive::CheckNotStopped() const {
  if (!stop_requested_.load()) return {};
  return hal::Status(hal::StatusCode::kStopped, "the robot was stopped by a signal");
}

hal::Status PiDrive::WaitUnlessStopped(hal::Timestamp end) {
  // In slices, so that a stop request ends the wait within one.
  constexpr hal::Duration kSlice = std::chrono::milliseconds(10);
  while (clock_.Now() < end) {
    if (hal::Status s = CheckNotStopped(); !s.ok()) return s;
    if (hal::Status s = clock_.WaitUntil(std::min(end, clock_.Now() + kSlice)); !s.ok()) return s;
  }
  return CheckNotStopped();
}

hal::Status PiDrive::Run(hal::Motion motion, hal::Duration duration) {
  if (hal::Status s = CheckNotStopped(); !s.ok()) return Refuse(s.code(), s.message());
  if (motion == hal::Motion::kStop) return Stop();
  if (duration < hal::Duration::zero() || duration > config_.max_primitive) {
    return Refuse(hal::StatusCode::kInvalidArgument,
                  std::string(hal::MotionName(motion)) + " for " + SecondsText(duration) +
                      ": the duration must be within 0.." + SecondsText(config_.max_primitive));
  }
  const int fired_before = watchdog_.Fired();
  if (hal::Status s = board_.Apply(CommandFor(config_, motion, config_.duty)); !s.ok()) return s;
  watchdog_.Arm(duration + config_.watchdog_grace);
  hal::Status waited = WaitUnlessStopped(clock_.Now() + duration);
  watchdog_.Disarm();
  hal::Status stopped = board_.Stop();
  if (!waited.ok()) return waited;
  if (!stopped.ok()) return stopped;
  if (watchdog_.Fired() != fired_before) {
    return hal::Status(hal::StatusCode::kStopped,
                       std::string(hal::MotionName(motion)) +
                           ": the wait overran and the watchdog stopped the motors");
  }
  return {};
}

hal::Status PiDrive::SetWheelDuty(double left, double right) {
  if (hal::Status s = CheckNotStopped(); !s.ok()) return Refuse(s.code(), s.message());
  if (!(std::abs(left) <= 1.0 && std::abs(right) <= 1.0)) {
    return Refuse(hal::StatusCode::kInvalidArgument, "wheel duty must be within -1..1");
  }
  auto sign = [](double x) { return x > 0.0 ? 1 : x < 0.0 ? -1 : 0; };
  const MotorCommand command{DirectionByte(config_, sign(left), sign(right)), std::abs(left),
                             std::abs(right)};
  if (hal::Status s = board_.Apply(command); !s.ok()) return s;
  if (command.direction == 0) {
    watchdog_.Disarm();
  } else {
    watchdog_.Arm(config_.max_primitive);
  }
  return {};
}

hal::Status PiDrive::Stop() {
  watchdog_.Disarm();
  return board_.Stop();
}

}  // namespace otslam::pi
