#include "hal/remote/socket.h"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace otslam::remote {
namespace {

hal::Status Unavailable(const std::string& what) {
  return hal::Status(hal::StatusCode::kUnavailable, what + ": " + std::strerror(errno));
}

// The addresses `host` names (numeric or resolved), for `port`.
hal::Result<addrinfo*> Resolve(const std::string& host, int port, bool passive) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = passive ? AI_PASSIVE : 0;
  addrinfo* found = nullptr;
  const int rc = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found);
  if (rc != 0) {
    return hal::Status(hal::StatusCode::kUnavailable,
                       "cannot resolve '" + host + "': " + gai_strerror(rc));
  }
  return found;
}

int MillisLeft(std::chrono::steady_clock::time_point deadline) {
  const auto left =
      std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
  return static_cast<int>(std::max<long long>(0, left.count()));
}

}  // namespace

hal::Result<int> ListenTcp(const std::string& address, int port) {
  auto found = Resolve(address, port, true);
  if (!found.ok()) return found.status();
  hal::Status last(hal::StatusCode::kUnavailable, "no address for '" + address + "'");
  int fd = -1;
  for (addrinfo* a = *found; a != nullptr && fd < 0; a = a->ai_next) {
    fd = socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    const int yes = 1;
    setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (bind(fd, a->ai_addr, a->ai_addrlen) != 0 || listen(fd, 4) != 0) {
      last = Unavailable("cannot listen on " + address + ":" + std::to_string(port));
      close(fd);
      fd = -1;
    }
  }
  freeaddrinfo(*found);
  if (fd < 0) return last;
  return fd;
}

int LocalPort(int fd) {
  sockaddr_storage addr{};
  socklen_t len = sizeof addr;
  getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  if (addr.ss_family == AF_INET6) return ntohs(reinterpret_cast<sockaddr_in6*>(&addr)->sin6_port);
  return ntohs(reinterpret_cast<sockaddr_in*>(&addr)->sin_port);
}

hal::Result<Connection> Connection::Connect(const std::string& host, int port,
                                            hal::Duration timeout) {
  auto found = Resolve(host, port, false);
  if (!found.ok()) return found.status();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  hal::Status last(hal::StatusCode::kUnavailable, "no address for '" + host + "'");
  int fd = -1;
  for (addrinfo* a = *found; a != nullptr && fd < 0; a = a->ai_next) {
    fd = socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, a->ai_protocol);
    if (fd < 0) continue;
    int rc = connect(fd, a->ai_addr, a->ai_addrlen);
    if (rc != 0 && errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      int error = ETIMEDOUT;
      if (poll(&p, 1, MillisLeft(deadline)) == 1) {
        socklen_t len = sizeof error;
        getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &len);
      }
      rc = error == 0 ? 0 : -1;
      errno = error;
    }
    if (rc != 0) {
      last = Unavailable("cannot connect to " + host + ":" + std::to_string(port));
      close(fd);
      fd = -1;
    }
  }
  freeaddrinfo(*found);
  if (fd < 0) return last;
  const int yes = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);  // one short line at a time
  return Connection(fd);
}

Connection::Connection(Connection&& other) noexcept
    : fd_(other.fd_), buffer_(std::move(other.buffer_)) {
  other.fd_ = -1;
}

Connection& Connection::operator=(Connection&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) close(fd_);
    fd_ = other.fd_;
    buffer_ = std::move(other.buffer_);
    other.fd_ = -1;
  }
  return *this;
}

Connection::~Connection() {
  if (fd_ >= 0) close(fd_);
}

hal::Status Connection::Send(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{fd_, POLLOUT, 0};
      if (poll(&p, 1, 10000) != 1) {
        return hal::Status(hal::StatusCode::kTimeout, "the peer does not read");
      }
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return Unavailable("connection lost while sending");
    bytes.remove_prefix(static_cast<size_t>(n));
  }
  return {};
}

hal::Status Connection::Fill(std::chrono::steady_clock::time_point deadline) {
  pollfd p{fd_, POLLIN, 0};
  const int ready = poll(&p, 1, MillisLeft(deadline));
  if (ready == 0) return hal::Status(hal::StatusCode::kTimeout, "no reply in time");
  if (ready < 0) return Unavailable("poll");
  char chunk[65536];
  const ssize_t n = recv(fd_, chunk, sizeof chunk, 0);
  if (n < 0 && (errno == EAGAIN || errno == EINTR)) return {};
  if (n <= 0) return hal::Status(hal::StatusCode::kUnavailable, "the connection was closed");
  buffer_.append(chunk, static_cast<size_t>(n));
  return {};
}

hal::Result<std::string> Connection::ReadLine(hal::Duration timeout, size_t max_bytes) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const size_t newline = buffer_.find('\n');
    if (newline != std::string::npos) {
      std::string line = buffer_.substr(0, newline);
      buffer_.erase(0, newline + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return line;
    }
    if (buffer_.size() > max_bytes) {
      return hal::Status(hal::StatusCode::kDeviceError,
                         "a line longer than " + std::to_string(max_bytes) + " bytes");
    }
    if (hal::Status s = Fill(deadline); !s.ok()) return s;
  }
}

hal::Result<std::string> Connection::ReadBytes(size_t n, hal::Duration timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (buffer_.size() < n) {
    if (hal::Status s = Fill(deadline); !s.ok()) return s;
  }
  std::string bytes = buffer_.substr(0, n);
  buffer_.erase(0, n);
  return bytes;
}

}  // namespace otslam::remote
