#include "hal/pi/testing/fake_gpio.h"

#include <algorithm>
#include <string>

namespace otslam::pi::testing {

hal::Status FakeClock::WaitUntil(hal::Timestamp t) {
  int64_t now = now_ns_.load();
  while (now < t.count() && !now_ns_.compare_exchange_weak(now, t.count())) {
  }
  return {};
}

hal::Status FakeGpio::Write(int line, bool value) {
  LineWrite write{clock_.Now(), line, value};
  {
    std::lock_guard lock(mutex_);
    if (failing_.count(line) != 0) {
      return hal::Status(hal::StatusCode::kDeviceError,
                         "fake gpio: line " + std::to_string(line) + " is gone");
    }
    writes_.push_back(write);
  }
  if (hook_) hook_(write);
  return {};
}

hal::Result<bool> FakeGpio::Read(int line) {
  std::lock_guard lock(mutex_);
  auto it = inputs_.find(line);
  return it != inputs_.end() && it->second;
}

hal::Result<std::optional<EdgeEvent>> FakeGpio::WaitEdge(int line, hal::Duration timeout) {
  const hal::Timestamp deadline = clock_.Now() + timeout;
  std::optional<EdgeEvent> event;
  {
    std::lock_guard lock(mutex_);
    auto& queue = edges_[line];
    if (!queue.empty() && queue.front().stamp <= deadline) {
      event = queue.front();
      queue.pop_front();
    }
  }
  (void)clock_.WaitUntil(event ? event->stamp : deadline);
  return event;
}

void FakeGpio::PushEdge(int line, EdgeEvent event) {
  std::lock_guard lock(mutex_);
  auto& queue = edges_[line];
  queue.insert(
      std::upper_bound(queue.begin(), queue.end(), event,
                       [](const EdgeEvent& a, const EdgeEvent& b) { return a.stamp < b.stamp; }),
      event);
}

void FakeGpio::SetInput(int line, bool value) {
  std::lock_guard lock(mutex_);
  inputs_[line] = value;
}

void FakeGpio::FailWritesTo(int line) {
  std::lock_guard lock(mutex_);
  failing_.insert(line);
}

std::vector<LineWrite> FakeGpio::Writes() const {
  std::lock_guard lock(mutex_);
  return writes_;
}

std::vector<LineWrite> FakeGpio::WritesTo(const std::set<int>& lines) const {
  std::vector<LineWrite> out;
  for (const auto& w : Writes()) {
    if (lines.count(w.line) != 0) out.push_back(w);
  }
  return out;
}

void FakeGpio::ClearWrites() {
  std::lock_guard lock(mutex_);
  writes_.clear();
}

std::vector<uint8_t> LatchedBytes(const std::vector<LineWrite>& writes, const DriveConfig& config,
                                  std::vector<std::string>* errors) {
  const int latch = config.latch_line;
  const int clock = config.clock_line;
  const int data = config.data_line;
  std::map<int, bool> level = {{latch, true}, {clock, true}, {data, false}};
  uint8_t shift = 0;
  std::vector<uint8_t> latched;
  for (const LineWrite& w : writes) {
    if (w.line != latch && w.line != clock && w.line != data) continue;
    const bool rising = w.value && !level[w.line];
    level[w.line] = w.value;
    if (w.line == clock && rising) {
      if (level[latch] && errors != nullptr) {
        errors->push_back("clocked with the latch high at t=" + std::to_string(w.t.count()));
      }
      shift = static_cast<uint8_t>((shift << 1) | (level[data] ? 1 : 0));
    }
    if (w.line == latch && rising) latched.push_back(shift);
  }
  return latched;
}

}  // namespace otslam::pi::testing
