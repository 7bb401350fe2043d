// What robotd does with each line a client sends: parse it strictly, run it on the robot, and
// say how it went. Kept apart from the sockets so that the command set can be tested (and
// fuzzed) line by line. A line that does not parse changes nothing on the robot and gets
// "error bad-request ..."; a command the robot refuses or fails gets the robot's status.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/markers/detection.h"
#include "core/markers/detector.h"
#include "hal/robot.h"

namespace otslam::remote {

// Runs the marker detector on a photo (robotd wires in core/markers' detector).
using Detector = std::function<std::vector<markers::MarkerDetection>(const cv::Mat& image)>;

// The marker detector of core/markers for photos of `camera`.
Detector MarkerDetector(camera::CameraModel camera, markers::DetectorOptions options);

enum class Channel { kControl, kVision };

class RobotSession {
 public:
  // `detector` may be empty: the vision server's detect command then says so.
  RobotSession(hal::Robot& robot, Detector detector);

  // The reply to one request line (without its newline): one or more lines, and for `photo` the
  // image bytes after the header line. `quit` is set when the client asked to close.
  std::string Handle(Channel channel, std::string_view line, bool* quit);
  // The first line a client reads on connecting.
  std::string Greeting(Channel channel) const;

 private:
  std::string Control(const std::vector<std::string_view>& words);
  std::string Vision(const std::vector<std::string_view>& words);
  std::string Common(const std::vector<std::string_view>& words, Channel channel, bool* handled);
  std::string Motion(hal::Motion motion, const std::vector<std::string_view>& words);
  std::string Pan(double angle_rad);
  std::string Range();
  std::string Photo(const std::vector<std::string_view>& words);
  std::string Detect();
  std::string Ok(std::vector<std::pair<std::string, std::string>> fields = {});

  hal::Robot& robot_;
  Detector detector_;
};

// One detection as the vision server writes it ("marker photo=3 id=2 index=0 points=..."), and
// back: the thesis's tuple plus the pose quality.
std::string FormatDetection(int photo, const markers::MarkerDetection& detection);

}  // namespace otslam::remote
