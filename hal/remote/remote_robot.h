// The `remote` backend: a hal::Robot whose devices are robotd's servers on another machine (or
// in another process), through the line protocol of docs/robot-protocol.md. Every HAL call is
// one request and one reply, in order, so the core runs unchanged on a laptop against the real
// robot; against `robotd --backend sim` the robot's clock still advances only in the waits the
// core asks for, and a run is the same as in-process.
#pragma once

#include <memory>
#include <string>

#include "hal/registry.h"
#include "hal/remote/protocol.h"
#include "hal/remote/request_channel.h"
#include "hal/robot.h"

namespace otslam::remote {

struct RemoteOptions {
  std::string host = "127.0.0.1";
  int control_port = 2001;
  int vision_port = 2002;
  hal::Duration connect_timeout = std::chrono::seconds(5);
  // Allowed for a reply beyond the robot time the request itself takes.
  hal::Duration reply_timeout = std::chrono::seconds(20);
};

class RemoteRobot : public hal::Robot,
                    hal::Clock,
                    hal::Drive,
                    hal::PanServo,
                    hal::Camera,
                    hal::RangeSensor {
 public:
  // Connects to both ports and reads the robot's description (backend, pan range).
  static hal::Result<std::unique_ptr<RemoteRobot>> Connect(const RemoteOptions& options);

  // "remote:sim" etc.: the backend robotd runs.
  std::string BackendName() const override { return "remote:" + remote_backend_; }
  hal::Clock& clock() override { return *this; }
  hal::Drive& drive() override { return *this; }
  hal::PanServo& pan() override { return *this; }
  hal::Camera& camera() override { return *this; }
  hal::RangeSensor& range() override { return *this; }

 private:
  RemoteRobot(RequestChannel control, RequestChannel vision, const RemoteOptions& options);

  hal::Timestamp Now() const override;
  hal::Status WaitUntil(hal::Timestamp t) override;
  hal::Status Run(hal::Motion motion, hal::Duration duration) override;
  hal::Status SetWheelDuty(double left, double right) override;
  hal::Status Stop() override;
  hal::Status SetAngle(double angle_rad) override;
  double Angle() const override { return angle_rad_; }
  hal::PanRange Range() const override { return range_; }
  hal::Result<hal::Photo> Capture() override;
  hal::Result<hal::RangeReading> Measure() override;

  // Sends `line` and reads the reply line; `extra` is robot time the request may take.
  hal::Result<Reply> Request(RequestChannel& channel, const std::string& line,
                             hal::Duration extra = hal::Duration::zero()) const;
  hal::Status Simple(const std::string& line, hal::Duration extra = hal::Duration::zero());

  // Mutable: Clock::Now() is const but asks the robot (and keeps its last answer).
  mutable RequestChannel control_;
  mutable RequestChannel vision_;
  mutable hal::Timestamp last_time_ = hal::Timestamp::zero();
  RemoteOptions options_;
  std::string remote_backend_;
  hal::PanRange range_;
  double angle_rad_ = 0.0;
};

// The `remote` backend: settings "host" (default 127.0.0.1), "control_port", "vision_port".
hal::Result<std::unique_ptr<hal::Robot>> OpenRemoteRobot(const hal::BackendOptions& options);

}  // namespace otslam::remote
