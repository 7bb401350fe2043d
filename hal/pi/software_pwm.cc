#include "hal/pi/software_pwm.h"

#include <algorithm>

namespace otslam::pi {

hal::Status RunPwmPeriod(Gpio& gpio, hal::Clock& clock, const std::vector<PwmChannel>& channels,
                         hal::Duration period, hal::Timestamp start) {
  std::vector<PwmChannel> falling;
  for (const PwmChannel& c : channels) {
    if (c.duty <= 0.0) continue;
    if (hal::Status s = gpio.Write(c.line, true); !s.ok()) return s;
    if (c.duty < 1.0) falling.push_back(c);
  }
  std::stable_sort(falling.begin(), falling.end(),
                   [](const PwmChannel& a, const PwmChannel& b) { return a.duty < b.duty; });
  for (const PwmChannel& c : falling) {
    const auto on = std::chrono::duration_cast<hal::Duration>(period * c.duty);
    if (hal::Status s = clock.WaitUntil(start + on); !s.ok()) return s;
    if (hal::Status s = gpio.Write(c.line, false); !s.ok()) return s;
  }
  return clock.WaitUntil(start + period);
}

SoftwarePwm::SoftwarePwm(Gpio& gpio, hal::Clock& clock, hal::Duration period)
    : gpio_(gpio), clock_(clock), period_(period), thread_([this] { Loop(); }) {}

SoftwarePwm::~SoftwarePwm() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
    channels_.clear();
  }
  changed_.notify_all();
  thread_.join();
}

void SoftwarePwm::Drive(std::vector<PwmChannel> channels) {
  std::unique_lock lock(mutex_);
  channels_ = std::move(channels);
  error_ = {};
  changed_.notify_all();
  if (channels_.empty()) changed_.wait(lock, [this] { return !busy_; });
}

hal::Status SoftwarePwm::LastError() {
  std::lock_guard lock(mutex_);
  return error_;
}

void SoftwarePwm::Loop() {
  std::unique_lock lock(mutex_);
  while (!quit_) {
    if (channels_.empty()) {
      changed_.wait(lock, [this] { return quit_ || !channels_.empty(); });
      continue;
    }
    const std::vector<PwmChannel> channels = channels_;
    busy_ = true;
    lock.unlock();
    hal::Status status = RunPwmPeriod(gpio_, clock_, channels, period_, clock_.Now());
    lock.lock();
    busy_ = false;
    if (!status.ok()) {
      error_ = status;
      channels_.clear();
    }
    changed_.notify_all();
  }
}

}  // namespace otslam::pi
