// robotd's two servers, the thesis's robot side (§3.5): control on TCP 2001 (motion, range,
// pan, clock) and vision on 2002 (photos, detections), both speaking the line protocol of
// docs/robot-protocol.md. One thread serves both, so the robot sees one command at a time in
// the order they arrived (the simulator behind it stays deterministic). Each port takes one
// client at a time and turns others away; lines are bounded in length and rate; a control
// client that goes away stops the motors.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "hal/remote/protocol.h"
#include "hal/remote/robot_session.h"
#include "hal/remote/socket.h"

namespace otslam::remote {

struct ServerOptions {
  std::string bind = "127.0.0.1";   // loopback unless told otherwise
  int control_port = kControlPort;  // 0: any free port (tests)
  int vision_port = kVisionPort;
  size_t max_line_bytes = kMaxLineBytes;
  // Lines per second and client beyond which reading pauses (the client is slowed, not
  // refused); 0: no limit.
  double max_lines_per_s = 1000.0;
  int burst_lines = 100;
  bool IsValid(std::string* error) const;
};

class RobotServer {
 public:
  // Binds both ports; kUnavailable when one is taken or the address is not local.
  static hal::Result<std::unique_ptr<RobotServer>> Listen(hal::Robot& robot, Detector detector,
                                                          const ServerOptions& options);
  ~RobotServer();

  int control_port() const;
  int vision_port() const;
  // Serves until Shutdown(); returns the number of requests served.
  long long Serve();
  // From any thread (async-signal-safe).
  void Shutdown();
  int shutdown_fd() const { return wake_[1]; }

 private:
  struct Client;
  RobotServer(hal::Robot& robot, Detector detector, const ServerOptions& options);
  void Accept(Channel channel);
  // Reads what arrived; false when the client is gone.
  bool Receive(Client& client);
  // Answers the complete lines received, as far as the client's rate allows; false when the
  // client is gone or asked to quit.
  bool Answer(Client& client);
  void Refill(Client& client) const;
  std::string TooLong() const;
  void Drop(Channel channel, const char* why);

  hal::Robot& robot_;
  RobotSession session_;
  ServerOptions options_;
  int listen_[2] = {-1, -1};  // by Channel
  std::unique_ptr<Client> clients_[2];
  int wake_[2] = {-1, -1};
  long long served_ = 0;
};

}  // namespace otslam::remote
