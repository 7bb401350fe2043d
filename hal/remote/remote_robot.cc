#include "hal/remote/remote_robot.h"

#include "core/util/log.h"

namespace otslam::remote {
namespace {

const char* MotionCode(hal::Motion motion) {
  switch (motion) {
    case hal::Motion::kTurnLeft:
      return "0";
    case hal::Motion::kForward:
      return "1";
    case hal::Motion::kTurnRight:
      return "2";
    case hal::Motion::kBackward:
      return "3";
    case hal::Motion::kStop:
      return "5";
    case hal::Motion::kArcLeft:
      return "20";
    case hal::Motion::kArcRight:
      return "21";
  }
  return "5";
}

hal::Status BadReply(const std::string& what) {
  return hal::Status(hal::StatusCode::kDeviceError, "robot reply: " + what);
}

hal::Result<hal::Duration> SecondsField(const Reply& reply, const std::string& key) {
  auto text = reply.Field(key);
  if (!text.ok()) return text.status();
  auto value = ParseSeconds(*text);
  if (!value) return BadReply(key + "=" + *text + " is not a time");
  return *value;
}

hal::Result<double> RealField(const Reply& reply, const std::string& key) {
  auto text = reply.Field(key);
  if (!text.ok()) return text.status();
  auto value = ParseReal(*text);
  if (!value) return BadReply(key + "=" + *text + " is not a number");
  return *value;
}

hal::Result<long long> IntegerField(const Reply& reply, const std::string& key, long long max) {
  auto text = reply.Field(key);
  if (!text.ok()) return text.status();
  auto value = ParseInteger(*text);
  if (!value || *value < 0 || *value > max) return BadReply(key + "=" + *text + " out of range");
  return *value;
}

// Reads the greeting and checks that the port speaks this protocol.
hal::Status ExpectGreeting(RequestChannel& connection, const char* channel, hal::Duration timeout) {
  auto line = connection.Greeting(timeout);
  if (!line.ok()) return line.status();
  const auto words = SplitWords(*line);
  if (words.size() >= 2 && words[0] == "error") return ParseReply(*line).status;
  if (words.size() < 3 || words[0] != "otslam-robot" ||
      words[1] != std::to_string(kProtocolVersion) || words[2] != channel) {
    return hal::Status(hal::StatusCode::kUnavailable, std::string("not an otslam robotd ") +
                                                          channel + " port (it said '" +
                                                          line->substr(0, 60) + "')");
  }
  return {};
}

}  // namespace

RemoteRobot::RemoteRobot(RequestChannel control, RequestChannel vision,
                         const RemoteOptions& options)
    : control_(std::move(control)), vision_(std::move(vision)), options_(options) {}

hal::Result<std::unique_ptr<RemoteRobot>> RemoteRobot::Connect(const RemoteOptions& options) {
  auto control = Connection::Connect(options.host, options.control_port, options.connect_timeout);
  if (!control.ok()) return control.status();
  RequestChannel control_channel(std::move(*control));
  if (hal::Status s = ExpectGreeting(control_channel, "control", options.connect_timeout);
      !s.ok()) {
    return s;
  }
  auto vision = Connection::Connect(options.host, options.vision_port, options.connect_timeout);
  if (!vision.ok()) return vision.status();
  RequestChannel vision_channel(std::move(*vision));
  if (hal::Status s = ExpectGreeting(vision_channel, "vision", options.connect_timeout); !s.ok()) {
    return s;
  }
  std::unique_ptr<RemoteRobot> robot(
      new RemoteRobot(std::move(control_channel), std::move(vision_channel), options));
  auto info = robot->Request(robot->control_, "info");
  if (!info.ok()) return info.status();
  auto backend = info->Field("backend");
  auto pan = RealField(*info, "pan");
  auto pan_min = RealField(*info, "pan_min");
  auto pan_max = RealField(*info, "pan_max");
  for (const hal::Status* s :
       {&backend.status(), &pan.status(), &pan_min.status(), &pan_max.status()}) {
    if (!s->ok()) return *s;
  }
  robot->remote_backend_ = *backend;
  robot->angle_rad_ = *pan;
  robot->range_ = {*pan_min, *pan_max};
  return robot;
}

hal::Result<Reply> RemoteRobot::Request(RequestChannel& channel, const std::string& line,
                                        hal::Duration extra) const {
  return channel.Request(line, options_.reply_timeout + extra);
}

hal::Status RemoteRobot::Simple(const std::string& line, hal::Duration extra) {
  auto reply = Request(control_, line, extra);
  return reply.ok() ? hal::Status() : reply.status();
}

hal::Timestamp RemoteRobot::Now() const {
  // Clock::Now() cannot fail. A robot that does not answer keeps the last time it gave (time
  // stands still, never runs back), and the next call that can fail reports the lost
  // connection.
  auto reply = Request(control_, "time");
  if (!reply.ok()) return last_time_;
  auto time = SecondsField(*reply, "time");
  if (time.ok()) last_time_ = *time;
  return last_time_;
}

hal::Status RemoteRobot::WaitUntil(hal::Timestamp t) {
  if (t < hal::Timestamp::zero()) t = hal::Timestamp::zero();
  return Simple("wait_until " + FormatSeconds(t), t);
}

hal::Status RemoteRobot::Run(hal::Motion motion, hal::Duration duration) {
  if (motion == hal::Motion::kStop) return Stop();
  if (duration < hal::Duration::zero()) {
    return hal::Status(hal::StatusCode::kInvalidArgument, "a negative duration");
  }
  return Simple(std::string(MotionCode(motion)) + " " + FormatSeconds(duration), duration);
}

hal::Status RemoteRobot::SetWheelDuty(double left, double right) {
  return Simple("duty " + FormatReal(left) + " " + FormatReal(right));
}

hal::Status RemoteRobot::Stop() { return Simple("5"); }

hal::Status RemoteRobot::SetAngle(double angle_rad) {
  auto reply = Request(control_, "pan " + FormatReal(angle_rad));
  if (!reply.ok()) return reply.status();
  auto angle = RealField(*reply, "angle");
  if (!angle.ok()) return angle.status();
  angle_rad_ = *angle;
  return {};
}

hal::Result<hal::RangeReading> RemoteRobot::Measure() {
  auto reply = Request(control_, "d");
  if (!reply.ok()) return reply.status();
  auto stamp = SecondsField(*reply, "stamp");
  if (!stamp.ok()) return stamp.status();
  hal::RangeReading reading;
  reading.stamp = *stamp;
  auto metres = reply->Field("m");
  if (!metres.ok()) return metres.status();
  if (*metres != "none") {
    auto value = RealField(*reply, "m");
    if (!value.ok()) return value.status();
    reading.distance_m = *value;
  }
  return reading;
}

hal::Result<hal::Photo> RemoteRobot::Capture() {
  auto reply = Request(vision_, "photo raw");
  if (!reply.ok()) return reply.status();
  // The pixels are read whatever else the reply says, so that they are not taken for the next
  // reply.
  auto bytes = IntegerField(*reply, "bytes", kMaxPayloadBytes);
  if (!bytes.ok()) return bytes.status();
  auto pixels = vision_.Payload(static_cast<size_t>(*bytes), options_.reply_timeout);
  if (!pixels.ok()) return pixels.status();
  auto number = IntegerField(*reply, "photo", 1ll << 40);
  auto stamp = SecondsField(*reply, "stamp");
  auto width = IntegerField(*reply, "width", kMaxImageSide);
  auto height = IntegerField(*reply, "height", kMaxImageSide);
  auto type = reply->Field("type");
  for (const hal::Status* s :
       {&number.status(), &stamp.status(), &width.status(), &height.status(), &type.status()}) {
    if (!s->ok()) return *s;
  }
  if (*type != "grey" && *type != "bgr") return BadReply("type=" + *type);
  const int channels = *type == "grey" ? 1 : 3;
  if (*bytes != *width * *height * channels) return BadReply("the byte count does not match");
  hal::Photo photo;
  photo.number = static_cast<int>(*number);
  photo.stamp = *stamp;
  photo.image.create(static_cast<int>(*height), static_cast<int>(*width),
                     channels == 1 ? CV_8UC1 : CV_8UC3);
  std::copy(pixels->begin(), pixels->end(), reinterpret_cast<char*>(photo.image.data));
  return photo;
}

hal::Result<std::unique_ptr<hal::Robot>> OpenRemoteRobot(const hal::BackendOptions& options) {
  RemoteOptions remote;
  for (const auto& [key, value] : options.settings) {
    if (key == "host") {
      remote.host = value;
    } else if (key == "control_port" || key == "vision_port") {
      const auto port = ParseInteger(value);
      if (!port || *port < 1 || *port > 65535) {
        return hal::Status(hal::StatusCode::kInvalidArgument,
                           "remote: " + key + "=" + value + " is not a port (1..65535)");
      }
      (key == "control_port" ? remote.control_port : remote.vision_port) = static_cast<int>(*port);
    } else if (key == "reply_timeout_s") {
      const auto seconds = ParseReal(value);
      if (!seconds || *seconds < 0.1 || *seconds > 3600.0) {
        return hal::Status(hal::StatusCode::kInvalidArgument,
                           "remote: reply_timeout_s=" + value + " is not 0.1 to 3600 seconds");
      }
      remote.reply_timeout =
          std::chrono::duration_cast<hal::Duration>(std::chrono::duration<double>(*seconds));
    } else {
      // Settings of other backends (a seed) belong to the robotd end.
      LOG_WARNING("remote: setting '" << key
                                      << "' ignored (known: host, control_port, "
                                         "vision_port, reply_timeout_s; the robot's own settings "
                                         "go to robotd)");
    }
  }
  auto robot = RemoteRobot::Connect(remote);
  if (!robot.ok()) return robot.status();
  return std::unique_ptr<hal::Robot>(std::move(*robot));
}

}  // namespace otslam::remote
