#include "hal/pi/watchdog.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <cassert>
#include <cerrno>
#include <system_error>

namespace otslam::pi {
namespace {

constexpr char kWake = 'w';
constexpr char kStop = 's';

void WriteByte(int fd, char byte) {
  while (write(fd, &byte, 1) < 0 && errno == EINTR) {
  }
}

}  // namespace

Watchdog::Watchdog(std::function<void(const std::string&)> stop, std::atomic<bool>& stop_requested)
    : stop_(std::move(stop)), stop_requested_(stop_requested) {
  if (pipe2(pipe_, O_CLOEXEC | O_NONBLOCK) != 0) {
    throw std::system_error(errno, std::generic_category(), "watchdog pipe");
  }
  thread_ = std::thread([this] { Loop(); });
}

Watchdog::~Watchdog() {
  quit_ = true;
  WriteByte(pipe_[1], kWake);
  thread_.join();
  close(pipe_[0]);
  close(pipe_[1]);
}

void Watchdog::Arm(hal::Duration timeout) {
  {
    std::lock_guard lock(mutex_);
    deadline_ = std::chrono::steady_clock::now() + timeout;
  }
  WriteByte(pipe_[1], kWake);
}

void Watchdog::Disarm() {
  std::lock_guard lock(mutex_);
  deadline_.reset();
}

void Watchdog::RequestStop() { WriteByte(pipe_[1], kStop); }

void Watchdog::Loop() {
  while (!quit_) {
    int timeout_ms = -1;
    bool expired = false;
    {
      std::lock_guard lock(mutex_);
      if (deadline_) {
        const auto left = *deadline_ - std::chrono::steady_clock::now();
        expired = left <= std::chrono::steady_clock::duration::zero();
        if (expired) deadline_.reset();
        timeout_ms = static_cast<int>(std::chrono::ceil<std::chrono::milliseconds>(left).count());
      }
    }
    if (expired) {
      ++fired_;
      stop_("watchdog: the primitive's time is up and its caller has not stopped the motors");
      continue;
    }
    pollfd fd{pipe_[0], POLLIN, 0};
    if (poll(&fd, 1, timeout_ms) <= 0) continue;
    char bytes[16];
    const ssize_t n = read(pipe_[0], bytes, sizeof bytes);
    for (ssize_t i = 0; i < n; ++i) {
      if (bytes[i] == kStop) {
        stop_requested_ = true;
        stop_("stop requested (signal)");
      }
    }
  }
}

namespace {

std::atomic<int> g_stop_fd{-1};
struct sigaction g_old_int;
struct sigaction g_old_term;

void OnStopSignal(int signal) {
  const int fd = g_stop_fd.load();
  if (fd >= 0) WriteByte(fd, kStop);
  struct sigaction fallback {};
  fallback.sa_handler = SIG_DFL;
  sigaction(signal, &fallback, nullptr);
}

}  // namespace

StopSignals::StopSignals(Watchdog& watchdog) {
  [[maybe_unused]] const int previous = g_stop_fd.exchange(watchdog.request_fd());
  assert(previous < 0 && "only one StopSignals at a time");
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &g_old_int);
  sigaction(SIGTERM, &action, &g_old_term);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
  g_stop_fd = -1;
}

}  // namespace otslam::pi
