// Stand-ins for the Pi's kernel devices, for tests on machines without a GPIO chip: a clock
// that advances only when waited on (so recorded times are exact) and a GPIO that records every
// write with its time and plays back scripted edge events. Nothing else of the Pi backend is
// faked: the drivers under test are the real ones.
#pragma once

#include <atomic>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "hal/pi/gpio.h"
#include "hal/pi/pi_config.h"

namespace otslam::pi::testing {

// Time stands still until someone waits; thread-safe.
class FakeClock : public hal::Clock {
 public:
  hal::Timestamp Now() const override { return hal::Timestamp(now_ns_.load()); }
  hal::Status WaitUntil(hal::Timestamp t) override;
  void Advance(hal::Duration d) { now_ns_ += d.count(); }

 private:
  std::atomic<int64_t> now_ns_{0};
};

struct LineWrite {
  hal::Timestamp t{};
  int line = 0;
  bool value = false;
  bool operator==(const LineWrite&) const = default;
};

class FakeGpio : public Gpio {
 public:
  explicit FakeGpio(FakeClock& clock) : clock_(clock) {}

  hal::Status Write(int line, bool value) override;
  hal::Result<bool> Read(int line) override;
  // Pops the earliest scripted edge of `line` if it comes within `timeout`, advancing the
  // clock to it (or by the whole timeout when none does).
  hal::Result<std::optional<EdgeEvent>> WaitEdge(int line, hal::Duration timeout) override;

  void PushEdge(int line, EdgeEvent event);
  void SetInput(int line, bool value);
  // Writes to `line` fail with kDeviceError from now on (a device that went away).
  void FailWritesTo(int line);
  // Called after every recorded write, outside the fake's lock (may call PushEdge).
  void OnWrite(std::function<void(const LineWrite&)> hook) { hook_ = std::move(hook); }

  std::vector<LineWrite> Writes() const;
  std::vector<LineWrite> WritesTo(const std::set<int>& lines) const;
  void ClearWrites();

 private:
  FakeClock& clock_;
  mutable std::mutex mutex_;
  std::vector<LineWrite> writes_;
  std::map<int, std::deque<EdgeEvent>> edges_;
  std::map<int, bool> inputs_;
  std::set<int> failing_;
  std::function<void(const LineWrite&)> hook_;
};

// What the motor board's 74HC595 shows on its outputs for a record of writes: it shifts `data`
// in on each rising `clock` edge and copies the shift register to its outputs on each rising
// `latch` edge (lines from `config`, the K0073's by default). Bits clocked while the latch is
// high (the outputs would show half a byte) are reported in `errors`.
std::vector<uint8_t> LatchedBytes(const std::vector<LineWrite>& writes,
                                  const DriveConfig& config = {},
                                  std::vector<std::string>* errors = nullptr);

}  // namespace otslam::pi::testing
