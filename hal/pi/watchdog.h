// The last line of safety for the motors, on its own thread so that it works when the thread
// driving the robot does not: a stalled caller (a primitive whose wait overran, a hung network
// client) and stop signals. It wakes at the deadline of the running primitive and stops the
// motors if nobody has; a stop request (from the SIGINT/SIGTERM handler, through a pipe since a
// signal handler may do little else) stops them at once and latches: every later motion is
// refused with kStopped.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "hal/clock.h"

namespace otslam::pi {

class Watchdog {
 public:
  // `stop` is called from the watchdog's thread; `stop_requested` is set when a stop request
  // arrives (it must outlive the watchdog).
  Watchdog(std::function<void(const std::string& why)> stop, std::atomic<bool>& stop_requested);
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  // Stops the motors `timeout` from now (real monotonic time) unless disarmed first.
  void Arm(hal::Duration timeout);
  void Disarm();
  // How many times the deadline passed with the watchdog armed.
  int Fired() const { return fired_.load(); }

  // Writing one byte to this descriptor requests a stop (async-signal-safe).
  int request_fd() const { return pipe_[1]; }
  void RequestStop();

 private:
  void Loop();

  std::function<void(const std::string&)> stop_;
  std::atomic<bool>& stop_requested_;
  int pipe_[2] = {-1, -1};
  std::mutex mutex_;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  std::atomic<int> fired_{0};
  std::atomic<bool> quit_{false};
  std::thread thread_;
};

// Installs SIGINT and SIGTERM handlers that request a stop through `watchdog` while this object
// lives. The first signal stops the robot and lets the program finish (saving its files); the
// handler then restores the default action, so a second signal ends the program at once.
class StopSignals {
 public:
  explicit StopSignals(Watchdog& watchdog);
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
};

}  // namespace otslam::pi
