#include "hal/pi/motor_board.h"

#include <cassert>
#include <cmath>

namespace otslam::pi {
namespace {

hal::Duration PeriodOf(double hz) { return hal::Seconds(1.0 / hz); }

}  // namespace

uint8_t DirectionByte(const DriveConfig& config, int left, int right) {
  uint8_t byte = 0;
  for (const MotorConfig& m : config.motors) {
    const int direction = m.side == Side::kLeft ? left : right;
    if (direction > 0) byte |= static_cast<uint8_t>(1u << m.forward_bit);
    if (direction < 0) byte |= static_cast<uint8_t>(1u << m.backward_bit);
  }
  return byte;
}

MotorCommand CommandFor(const DriveConfig& config, hal::Motion motion, double duty) {
  // Per side: direction and whether it is powered (released sides get no duty).
  int left = 0;
  int right = 0;
  switch (motion) {
    case hal::Motion::kForward:
      left = right = 1;
      break;
    case hal::Motion::kBackward:
      left = right = -1;
      break;
    case hal::Motion::kTurnLeft:
      left = -1;
      right = 1;
      break;
    case hal::Motion::kTurnRight:
      left = 1;
      right = -1;
      break;
    case hal::Motion::kArcLeft:
      right = 1;
      break;
    case hal::Motion::kArcRight:
      left = 1;
      break;
    case hal::Motion::kStop:
      break;
  }
  return {DirectionByte(config, left, right), left != 0 ? duty : 0.0, right != 0 ? duty : 0.0};
}

MotorBoard::MotorBoard(Gpio& gpio, hal::Clock& clock, DriveConfig config)
    : gpio_(gpio),
      clock_(clock),
      config_(std::move(config)),
      pwm_(gpio_, pwm_clock_, PeriodOf(config_.pwm_hz)) {}

MotorBoard::~MotorBoard() { (void)Stop(); }

hal::Status MotorBoard::Apply(const MotorCommand& command) {
  std::lock_guard lock(mutex_);
  hal::Status status = ApplyLocked(command);
  if (!status.ok()) (void)Stop();
  return status;
}

hal::Status MotorBoard::ApplyLocked(const MotorCommand& command) {
  assert(command.left_duty >= 0.0 && command.left_duty <= 1.0);
  assert(command.right_duty >= 0.0 && command.right_duty <= 1.0);
  if (hal::Status s = ShiftOut(command.direction); !s.ok()) return s;
  std::vector<PwmChannel> channels;
  bool fractional = false;
  for (const MotorConfig& m : config_.motors) {
    const double duty = m.side == Side::kLeft ? command.left_duty : command.right_duty;
    channels.push_back({m.enable_line, duty});
    fractional = fractional || (duty > 0.0 && duty < 1.0);
  }
  if (fractional) {
    pwm_.Drive(std::move(channels));
    return {};
  }
  pwm_.Drive({});
  for (const PwmChannel& c : channels) {
    if (hal::Status s = gpio_.Write(c.line, c.duty > 0.0); !s.ok()) return s;
  }
  return {};
}

hal::Status MotorBoard::Stop() {
  std::lock_guard lock(mutex_);
  // Release first (the wheels stop pulling at once), then make sure the enables are low.
  hal::Status first = ShiftOut(0x00);
  pwm_.Drive({});
  for (const MotorConfig& m : config_.motors) {
    hal::Status s = gpio_.Write(m.enable_line, false);
    if (first.ok()) first = s;
  }
  return first;
}

hal::Status MotorBoard::ShiftOut(uint8_t byte) {
  // latch low; per bit, MSB first: clock low, data, clock high; latch high.
  auto edge = [this](int line, bool value) {
    hal::Status s = gpio_.Write(line, value);
    if (s.ok()) s = clock_.WaitFor(config_.shift_edge);
    return s;
  };
  if (hal::Status s = edge(config_.latch_line, false); !s.ok()) return s;
  for (int bit = 7; bit >= 0; --bit) {
    if (hal::Status s = edge(config_.clock_line, false); !s.ok()) return s;
    if (hal::Status s = edge(config_.data_line, ((byte >> bit) & 1u) != 0); !s.ok()) return s;
    if (hal::Status s = edge(config_.clock_line, true); !s.ok()) return s;
  }
  return edge(config_.latch_line, true);
}

}  // namespace otslam::pi
