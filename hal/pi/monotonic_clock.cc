#include "hal/pi/monotonic_clock.h"

#include <time.h>

#include <algorithm>

namespace otslam::pi {
namespace {

// Sleeping is accurate to tens of microseconds on a Pi; the last stretch is spun.
constexpr std::chrono::nanoseconds kSpin = std::chrono::microseconds(200);
// Long waits are slept in slices (a suspended process does not oversleep by much).
constexpr std::chrono::nanoseconds kSlice = std::chrono::milliseconds(100);

}  // namespace

MonotonicClock::MonotonicClock() : origin_(ReadMonotonic()) {}

std::chrono::nanoseconds MonotonicClock::ReadMonotonic() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return std::chrono::seconds(ts.tv_sec) + std::chrono::nanoseconds(ts.tv_nsec);
}

hal::Timestamp MonotonicClock::Now() const { return ReadMonotonic() - origin_; }

hal::Status MonotonicClock::WaitUntil(hal::Timestamp t) {
  for (;;) {
    const hal::Duration left = t - Now();
    if (left <= hal::Duration::zero()) return {};
    if (left <= kSpin) continue;  // spin
    const auto nap = std::min(left - kSpin, kSlice);
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(nap.count() / 1000000000);
    ts.tv_nsec = static_cast<long>(nap.count() % 1000000000);
    nanosleep(&ts, nullptr);  // EINTR just loops
  }
}

}  // namespace otslam::pi
