#include "hal/remote/robot_server.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

#include "core/util/log.h"
#include "hal/remote/protocol.h"

namespace otslam::remote {
namespace {

using SteadyClock = std::chrono::steady_clock;

constexpr size_t kMaxBufferedBytes = 65536;  // received but not yet answered, per client

const char* ChannelName(Channel channel) {
  return channel == Channel::kControl ? "control" : "vision";
}

}  // namespace

struct RobotServer::Client {
  Channel channel;
  Connection connection;
  std::string input;
  bool discarding = false;  // inside a line that was too long, until its newline
  double tokens = 0.0;
  SteadyClock::time_point refilled = SteadyClock::now();
};

bool ServerOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& why) {
    if (error != nullptr) *error = why;
    return false;
  };
  if (control_port < 0 || control_port > 65535 || vision_port < 0 || vision_port > 65535) {
    return fail("ports must be within 0..65535");
  }
  if (control_port != 0 && control_port == vision_port) return fail("the two ports must differ");
  if (max_line_bytes < 16 || max_line_bytes > 65536) return fail("max line within 16..65536");
  if (!(max_lines_per_s >= 0.0) || burst_lines < 1) return fail("rate >= 0, burst >= 1");
  return true;
}

RobotServer::RobotServer(hal::Robot& robot, Detector detector, const ServerOptions& options)
    : robot_(robot), session_(robot, std::move(detector)), options_(options) {}

RobotServer::~RobotServer() {
  for (int fd : listen_) {
    if (fd >= 0) close(fd);
  }
  for (int fd : wake_) {
    if (fd >= 0) close(fd);
  }
}

hal::Result<std::unique_ptr<RobotServer>> RobotServer::Listen(hal::Robot& robot, Detector detector,
                                                              const ServerOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) return hal::Status(hal::StatusCode::kInvalidArgument, error);
  std::unique_ptr<RobotServer> server(new RobotServer(robot, std::move(detector), options));
  if (pipe2(server->wake_, O_CLOEXEC | O_NONBLOCK) != 0) {
    return hal::Status(hal::StatusCode::kUnavailable, "cannot make a pipe");
  }
  const int ports[2] = {options.control_port, options.vision_port};
  for (int i = 0; i < 2; ++i) {
    auto fd = ListenTcp(options.bind, ports[i]);
    if (!fd.ok()) return fd.status();
    server->listen_[i] = *fd;
  }
  return server;
}

int RobotServer::control_port() const { return LocalPort(listen_[0]); }
int RobotServer::vision_port() const { return LocalPort(listen_[1]); }

void RobotServer::Shutdown() {
  const char byte = 'q';
  [[maybe_unused]] const ssize_t n = write(wake_[1], &byte, 1);
}

void RobotServer::Refill(Client& client) const {
  const auto now = SteadyClock::now();
  const double elapsed = std::chrono::duration<double>(now - client.refilled).count();
  client.tokens =
      std::min<double>(options_.burst_lines, client.tokens + elapsed * options_.max_lines_per_s);
  client.refilled = now;
}

long long RobotServer::Serve() {
  for (;;) {
    // Answer the lines that are in and allowed; then wait for more input, a new client, the
    // next token of a client over its rate, or the shutdown.
    int timeout_ms = -1;
    for (Channel channel : {Channel::kControl, Channel::kVision}) {
      auto& client = clients_[static_cast<int>(channel)];
      if (client && !Answer(*client)) Drop(channel, "the client went away");
      if (client && client->input.find('\n') != std::string::npos) {  // over its rate
        const double wait_s = (1.0 - client->tokens) / options_.max_lines_per_s;
        const int ms = static_cast<int>(wait_s * 1000.0) + 1;
        timeout_ms = timeout_ms < 0 ? ms : std::min(timeout_ms, ms);
      }
    }
    std::vector<pollfd> fds = {
        {wake_[0], POLLIN, 0}, {listen_[0], POLLIN, 0}, {listen_[1], POLLIN, 0}};
    for (const auto& client : clients_) {
      // A client far ahead of its rate is not read from: TCP then slows it down.
      const bool read = client && client->input.size() < kMaxBufferedBytes;
      fds.push_back({read ? client->connection.fd() : -1, POLLIN, 0});  // -1: ignored
    }
    if (poll(fds.data(), fds.size(), timeout_ms) < 0) {
      if (errno == EINTR) continue;
      LOG_ERROR("robotd: poll failed");
      break;
    }
    if (fds[0].revents != 0) break;
    if (fds[1].revents != 0) Accept(Channel::kControl);
    if (fds[2].revents != 0) Accept(Channel::kVision);
    for (Channel channel : {Channel::kControl, Channel::kVision}) {
      const int i = static_cast<int>(channel);
      if (fds[3 + i].fd >= 0 && fds[3 + i].revents != 0 && clients_[i] && !Receive(*clients_[i])) {
        Drop(channel, "the client went away");
      }
    }
  }
  for (Channel channel : {Channel::kControl, Channel::kVision}) {
    if (clients_[static_cast<int>(channel)]) Drop(channel, "robotd is shutting down");
  }
  return served_;
}

void RobotServer::Accept(Channel channel) {
  const int fd =
      accept4(listen_[static_cast<int>(channel)], nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
  if (fd < 0) return;
  auto& slot = clients_[static_cast<int>(channel)];
  if (slot) {
    Connection refused(fd);
    (void)refused.Send("error busy another client is connected to the " +
                       std::string(ChannelName(channel)) + " port\n");
    LOG_INFO("robotd: turned away a second " << ChannelName(channel) << " client");
    return;
  }
  slot = std::make_unique<Client>(Client{channel,
                                         Connection(fd),
                                         {},
                                         false,
                                         static_cast<double>(options_.burst_lines),
                                         SteadyClock::now()});
  LOG_INFO("robotd: " << ChannelName(channel) << " client connected");
  if (!slot->connection.Send(session_.Greeting(channel)).ok()) Drop(channel, "greeting failed");
}

bool RobotServer::Receive(Client& client) {
  char chunk[4096];
  const ssize_t n = recv(client.connection.fd(), chunk, sizeof chunk, 0);
  if (n < 0 && (errno == EAGAIN || errno == EINTR)) return true;
  if (n <= 0) return false;
  client.input.append(chunk, static_cast<size_t>(n));
  if (client.input.find('\n') == std::string::npos &&
      client.input.size() > options_.max_line_bytes) {
    // Most of an overlong line: keep none of it, say so once, skip to its end.
    client.input.clear();
    if (!client.discarding) {
      client.discarding = true;
      return client.connection.Send(TooLong()).ok();
    }
  }
  return true;
}

std::string RobotServer::TooLong() const {
  return BadRequestLine("line longer than " + std::to_string(options_.max_line_bytes) +
                        " bytes: ignored");
}

bool RobotServer::Answer(Client& client) {
  const bool limited = options_.max_lines_per_s > 0.0;
  for (;;) {
    const size_t newline = client.input.find('\n');
    if (newline == std::string::npos) return true;
    if (limited) {
      Refill(client);
      if (client.tokens < 1.0) return true;  // the rest waits
    }
    std::string line = client.input.substr(0, newline);
    client.input.erase(0, newline + 1);
    if (client.discarding) {  // the end of an overlong line
      client.discarding = false;
      continue;
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (limited) client.tokens -= 1.0;
    bool quit = false;
    const std::string reply = line.size() > options_.max_line_bytes
                                  ? TooLong()
                                  : session_.Handle(client.channel, line, &quit);
    ++served_;
    // The order in which the two channels' lines were served, for tracing a run (-vv).
    LOG_DEBUG("robotd: " << ChannelName(client.channel) << " '" << line.substr(0, 60) << "' -> '"
                         << reply.substr(0, std::min<size_t>(reply.find('\n'), 80)) << "'");
    if (!client.connection.Send(reply).ok() || quit) return false;
  }
}

void RobotServer::Drop(Channel channel, const char* why) {
  LOG_INFO("robotd: " << ChannelName(channel) << " client dropped: " << why);
  clients_[static_cast<int>(channel)].reset();
  if (channel == Channel::kControl) {
    if (hal::Status s = robot_.drive().Stop(); !s.ok()) {
      LOG_ERROR("robotd: stopping the motors failed: " << s.ToString());
    }
  }
}

}  // namespace otslam::remote
