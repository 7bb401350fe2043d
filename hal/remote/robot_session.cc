#include "hal/remote/robot_session.h"

#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "core/io/png.h"
#include "hal/remote/protocol.h"

namespace otslam::remote {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

const char* kControlHelp =
    "commands: 0 T (turn left) | 1 T (forward) | 2 T (turn right) | 3 T (backward) | "
    "20 T / 21 T (arc left/right) | 5 (stop) | d (range) | 22 DEG (pan) | pan RAD | "
    "duty L R | time | wait S | wait_until T | info | quit   (T, S in seconds)";
const char* kVisionHelp =
    "commands: p or detect (photo + markers) | photo [raw|png] | time | info | quit";

// For people reading along (degrees, centimetres): six significant digits. The exact SI value
// is always beside it.
std::string Rounded(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string Join(const std::vector<double>& values) {
  std::string text;
  for (double v : values) text += (text.empty() ? "" : ",") + FormatReal(v);
  return text;
}

}  // namespace

Detector MarkerDetector(camera::CameraModel camera, markers::DetectorOptions options) {
  return [camera = std::move(camera), options = std::move(options)](const cv::Mat& image) {
    return markers::DetectMarkers(image, camera, options);
  };
}

RobotSession::RobotSession(hal::Robot& robot, Detector detector)
    : robot_(robot), detector_(std::move(detector)) {}

std::string RobotSession::Greeting(Channel channel) const {
  return "otslam-robot " + std::to_string(kProtocolVersion) + " " +
         (channel == Channel::kControl ? "control" : "vision") +
         " backend=" + robot_.BackendName() + " (help lists the commands)\n";
}

std::string RobotSession::Ok(std::vector<std::pair<std::string, std::string>> fields) {
  fields.insert(fields.begin(), {"time", FormatSeconds(robot_.clock().Now())});
  return OkLine(fields);
}

std::string RobotSession::Handle(Channel channel, std::string_view line, bool* quit) {
  for (char c : line) {
    if (static_cast<unsigned char>(c) < 0x20 && c != '\t') {
      return BadRequestLine("control characters in the line");
    }
    if (static_cast<unsigned char>(c) >= 0x7f) return BadRequestLine("not plain ASCII");
  }
  const std::vector<std::string_view> words = SplitWords(line);
  if (words.empty()) return BadRequestLine("empty line (try: help)");
  if (words[0] == "quit" && words.size() == 1) {
    *quit = true;
    return OkLine({{"bye", "1"}});
  }
  bool handled = false;
  std::string reply = Common(words, channel, &handled);
  if (handled) return reply;
  return channel == Channel::kControl ? Control(words) : Vision(words);
}

std::string RobotSession::Common(const std::vector<std::string_view>& words, Channel channel,
                                 bool* handled) {
  *handled = true;
  const std::string_view command = words[0];
  if (command == "help" && words.size() == 1) {
    return std::string("ok ") + (channel == Channel::kControl ? kControlHelp : kVisionHelp) + "\n";
  }
  if (command == "time" && words.size() == 1) return Ok();
  if (command == "info" && words.size() == 1) {
    const hal::PanRange range = robot_.pan().Range();
    return Ok({{"backend", robot_.BackendName()},
               {"pan", FormatReal(robot_.pan().Angle())},
               {"pan_min", FormatReal(range.min_rad)},
               {"pan_max", FormatReal(range.max_rad)},
               {"protocol", std::to_string(kProtocolVersion)}});
  }
  *handled = false;
  return {};
}

std::string RobotSession::Control(const std::vector<std::string_view>& words) {
  const std::string_view command = words[0];
  struct Code {
    const char* word;
    hal::Motion motion;
  };
  static constexpr Code kMotions[] = {
      {"0", hal::Motion::kTurnLeft}, {"1", hal::Motion::kForward},  {"2", hal::Motion::kTurnRight},
      {"3", hal::Motion::kBackward}, {"20", hal::Motion::kArcLeft}, {"21", hal::Motion::kArcRight},
  };
  for (const Code& code : kMotions) {
    if (command == code.word) return Motion(code.motion, words);
  }
  if (command == "5") {
    if (words.size() > 2 || (words.size() == 2 && !ParseSeconds(words[1]))) {
      return BadRequestLine("usage: 5 [T]");
    }
    if (hal::Status s = robot_.drive().Stop(); !s.ok()) return ErrorLine(s);
    return Ok();
  }
  if (command == "d" && words.size() == 1) return Range();
  if (command == "22" || command == "pan") {
    const auto value = words.size() == 2 ? ParseReal(words[1]) : std::nullopt;
    if (!value) return BadRequestLine(command == "22" ? "usage: 22 DEGREES" : "usage: pan RADIANS");
    return Pan(command == "22" ? *value * kDegree : *value);
  }
  if (command == "duty") {
    const auto left = words.size() == 3 ? ParseReal(words[1]) : std::nullopt;
    const auto right = words.size() == 3 ? ParseReal(words[2]) : std::nullopt;
    if (!left || !right) return BadRequestLine("usage: duty LEFT RIGHT (each -1..1)");
    if (hal::Status s = robot_.drive().SetWheelDuty(*left, *right); !s.ok()) return ErrorLine(s);
    return Ok();
  }
  if (command == "wait" || command == "wait_until") {
    const auto value = words.size() == 2 ? ParseSeconds(words[1]) : std::nullopt;
    if (!value) return BadRequestLine("usage: " + std::string(command) + " SECONDS");
    hal::Clock& clock = robot_.clock();
    const hal::Status s = command == "wait" ? clock.WaitFor(*value) : clock.WaitUntil(*value);
    if (!s.ok()) return ErrorLine(s);
    return Ok();
  }
  return BadRequestLine("unknown command '" + std::string(command.substr(0, 20)) +
                        "' on the control port (try: help)");
}

std::string RobotSession::Motion(hal::Motion motion, const std::vector<std::string_view>& words) {
  const auto duration = words.size() == 2 ? ParseSeconds(words[1]) : std::nullopt;
  if (!duration) {
    return BadRequestLine("usage: " + std::string(words[0]) + " SECONDS (" +
                          hal::MotionName(motion) + ")");
  }
  if (hal::Status s = robot_.drive().Run(motion, *duration); !s.ok()) return ErrorLine(s);
  return Ok();
}

std::string RobotSession::Pan(double angle_rad) {
  if (hal::Status s = robot_.pan().SetAngle(angle_rad); !s.ok()) return ErrorLine(s);
  const double angle = robot_.pan().Angle();
  return Ok({{"angle", FormatReal(angle)}, {"angle_deg", Rounded(angle / kDegree)}});
}

std::string RobotSession::Range() {
  auto reading = robot_.range().Measure();
  if (!reading.ok()) return ErrorLine(reading.status());
  const auto& d = reading->distance_m;
  return OkLine({{"time", FormatSeconds(robot_.clock().Now())},
                 {"stamp", FormatSeconds(reading->stamp)},
                 {"m", d ? FormatReal(*d) : "none"},
                 {"cm", d ? Rounded(*d * 100.0) : "none"}});
}

std::string RobotSession::Vision(const std::vector<std::string_view>& words) {
  const std::string_view command = words[0];
  if ((command == "p" || command == "detect") && words.size() == 1) return Detect();
  if (command == "photo" && words.size() <= 2) return Photo(words);
  return BadRequestLine("unknown command '" + std::string(command.substr(0, 20)) +
                        "' on the vision port (try: help)");
}

std::string RobotSession::Photo(const std::vector<std::string_view>& words) {
  const std::string_view encoding = words.size() == 2 ? words[1] : "raw";
  if (encoding != "raw" && encoding != "png") return BadRequestLine("usage: photo [raw|png]");
  auto photo = robot_.camera().Capture();
  if (!photo.ok()) return ErrorLine(photo.status());
  const cv::Mat& image = photo->image;
  std::string bytes;
  if (encoding == "png") {
    bytes = io::EncodePng(image);
  } else {
    const cv::Mat packed = image.isContinuous() ? image : image.clone();
    bytes.assign(reinterpret_cast<const char*>(packed.data), packed.total() * packed.elemSize());
  }
  return OkLine({{"photo", std::to_string(photo->number)},
                 {"stamp", FormatSeconds(photo->stamp)},
                 {"time", FormatSeconds(robot_.clock().Now())},
                 {"width", std::to_string(image.cols)},
                 {"height", std::to_string(image.rows)},
                 {"type", image.channels() == 1 ? "grey" : "bgr"},
                 {"encoding", std::string(encoding)},
                 {"bytes", std::to_string(bytes.size())}}) +
         bytes;
}

std::string RobotSession::Detect() {
  if (!detector_) {
    return ErrorLine(hal::Status(hal::StatusCode::kUnavailable,
                                 "this robotd has no marker detector (photo still works)"));
  }
  auto photo = robot_.camera().Capture();
  if (!photo.ok()) return ErrorLine(photo.status());
  std::vector<markers::MarkerDetection> detections;
  try {
    detections = detector_(photo->image);
  } catch (const std::invalid_argument& e) {  // a photo the detector cannot take (its size)
    return ErrorLine(
        hal::Status(hal::StatusCode::kDeviceError, std::string("detector: ") + e.what()));
  }
  std::string reply = OkLine({{"photo", std::to_string(photo->number)},
                              {"stamp", FormatSeconds(photo->stamp)},
                              {"time", FormatSeconds(robot_.clock().Now())},
                              {"found", detections.empty() ? "0" : "1"},
                              {"markers", std::to_string(detections.size())}});
  for (const auto& d : detections) reply += FormatDetection(photo->number, d);
  return reply;
}

std::string FormatDetection(int photo, const markers::MarkerDetection& d) {
  std::vector<double> points;
  for (const Eigen::Vector2d& p : d.points) points.insert(points.end(), {p.x(), p.y()});
  const Eigen::Matrix3d R = d.T_camera_marker.rotation();
  const Eigen::Vector3d t = d.T_camera_marker.translation();
  std::vector<double> r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.push_back(R(i, j));
  }
  return "marker photo=" + std::to_string(photo) + " id=" + std::to_string(d.id) +
         " index=" + std::to_string(d.index_in_photo) + " points=" + Join(points) +
         " centroid=" + Join({d.centroid.x(), d.centroid.y()}) + " R=" + Join(r) +
         " t=" + Join({t.x(), t.y(), t.z()}) + " rms_px=" + FormatReal(d.rms_px) +
         " ambiguity=" + FormatReal(d.ambiguity) + "\n";
}

}  // namespace otslam::remote
