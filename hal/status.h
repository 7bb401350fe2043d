// Errors at the HAL boundary are values, not exceptions: a backend that loses its camera or
// misses a deadline says so and the caller decides (usually: stop the motors and report).
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>

namespace otslam::hal {

enum class StatusCode {
  kOk,
  kInvalidArgument,  // the request itself is wrong (duration too long, angle out of range)
  kDeviceError,      // the hardware or the simulator failed to do what was asked
  kTimeout,          // a deadline passed (no frame, no reply from a remote robot)
  kUnavailable,      // the backend or the device is not there (no camera, robot not connected)
  kStopped,          // the robot was stopped by a safety mechanism (signal, watchdog, lost client)
};

const char* StatusCodeName(StatusCode code);

class [[nodiscard]] Status {
 public:
  Status() = default;  // ok
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}
  static Status Ok() { return {}; }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  // "device error: camera: no frame within 2 s"
  std::string ToString() const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

// A value or the Status saying why there is none (std::expected is C++23).
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}         // NOLINT: implicit on purpose
  Result(Status status) : status_(std::move(status)) {  // NOLINT: implicit on purpose
    assert(!status_.ok() && "a Result without a value needs an error status");
  }

  bool ok() const { return value_.has_value(); }
  const Status& status() const { return status_; }
  T& value() & {
    assert(ok());
    return *value_;
  }
  const T& value() const& {
    assert(ok());
    return *value_;
  }
  T&& value() && {
    assert(ok());
    return std::move(*value_);
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

 private:
  std::optional<T> value_;
  Status status_;
};

}  // namespace otslam::hal
