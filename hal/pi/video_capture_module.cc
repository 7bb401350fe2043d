// The module libotslam_video_capture.so: cv::VideoCapture on V4L2 for video_capture_camera.cc,
// in a shared object of its own so that only a run with a USB camera loads OpenCV's video I/O.
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/videoio.hpp>

#include "hal/pi/video_capture_api.h"

namespace {

void* Open(int device, int width, int height, double exposure_s, std::string* error) {
  // A missing device is our error to report, not OpenCV's warning on the terminal.
  const auto log_level = cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  auto capture = std::make_unique<cv::VideoCapture>(device, cv::CAP_V4L2);
  cv::utils::logging::setLogLevel(log_level);
  const std::string name = "/dev/video" + std::to_string(device);
  if (!capture->isOpened()) {
    *error = "no video capture device " + name;
    return nullptr;
  }
  capture->set(cv::CAP_PROP_FRAME_WIDTH, width);
  capture->set(cv::CAP_PROP_FRAME_HEIGHT, height);
  if (exposure_s > 0.0) {
    capture->set(cv::CAP_PROP_AUTO_EXPOSURE, 1);  // V4L2: 1 = manual
    // V4L2's exposure_absolute is in units of 100 us.
    capture->set(cv::CAP_PROP_EXPOSURE, exposure_s * 1e4);
  }
  const int got_width = static_cast<int>(capture->get(cv::CAP_PROP_FRAME_WIDTH));
  const int got_height = static_cast<int>(capture->get(cv::CAP_PROP_FRAME_HEIGHT));
  if (got_width != width || got_height != height) {
    *error = name + " gives " + std::to_string(got_width) + "x" + std::to_string(got_height) +
             ", not " + std::to_string(width) + "x" + std::to_string(height);
    return nullptr;
  }
  return capture.release();
}

bool Read(void* capture, cv::Mat* frame) {
  return static_cast<cv::VideoCapture*>(capture)->read(*frame) && !frame->empty();
}

void Close(void* capture) { delete static_cast<cv::VideoCapture*>(capture); }

constexpr otslam::pi::VideoCaptureApi kApi{Open, Read, Close};

}  // namespace

extern "C" __attribute__((visibility("default"))) const void* otslam_video_capture_api() {
  return &kApi;
}
