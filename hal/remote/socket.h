// The little TCP the robot protocol needs, on POSIX sockets: listening and connecting, and a
// connection that reads bounded lines and exact byte counts with timeouts. Errors are hal
// statuses: kUnavailable for a peer that is not there or went away, kTimeout for one that is
// too slow.
#pragma once

#include <string>
#include <string_view>

#include "hal/clock.h"
#include "hal/status.h"

namespace otslam::remote {

// A listening socket on `address` (an IPv4 or IPv6 literal, or a host name) and `port` (0: any
// free port). Owned by the caller (close it).
hal::Result<int> ListenTcp(const std::string& address, int port);
int LocalPort(int fd);

class Connection {
 public:
  // Connects to `host`:`port` within `timeout`.
  static hal::Result<Connection> Connect(const std::string& host, int port, hal::Duration timeout);
  explicit Connection(int fd) : fd_(fd) {}
  Connection(Connection&& other) noexcept;
  Connection& operator=(Connection&& other) noexcept;
  ~Connection();

  hal::Status Send(std::string_view bytes);
  // One line without its '\n' (and a '\r' before it). Longer than `max_bytes`: kDeviceError.
  hal::Result<std::string> ReadLine(hal::Duration timeout, size_t max_bytes);
  hal::Result<std::string> ReadBytes(size_t n, hal::Duration timeout);
  int fd() const { return fd_; }

 private:
  hal::Status Fill(std::chrono::steady_clock::time_point deadline);

  int fd_ = -1;
  std::string buffer_;  // received, not yet consumed
};

}  // namespace otslam::remote
