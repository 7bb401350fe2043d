// OpenCV VideoCapture as a hal::Camera (declared in cameras.h).
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "hal/pi/cameras.h"

namespace otslam::pi {
namespace {

class VideoCaptureCamera : public hal::Camera {
 public:
  VideoCaptureCamera(cv::VideoCapture capture, const CameraConfig& config, hal::Clock& clock)
      : capture_(std::move(capture)), config_(config), clock_(clock) {}

  hal::Result<hal::Photo> Capture() override {
    cv::Mat frame;
    // V4L2 keeps a few frames queued: drop the stale ones so the photo is of now.
    for (int i = 0; i <= config_.flush_frames; ++i) {
      if (!capture_.read(frame) || frame.empty()) {
        return hal::Status(
            hal::StatusCode::kDeviceError,
            "video capture /dev/video" + std::to_string(config_.device) + ": no frame");
      }
    }
    hal::Photo photo;
    photo.stamp = clock_.Now();
    photo.number = ++count_;
    if (config_.colour == (frame.channels() == 3)) {
      photo.image = frame;
    } else {
      cv::cvtColor(frame, photo.image, config_.colour ? cv::COLOR_GRAY2BGR : cv::COLOR_BGR2GRAY);
    }
    return photo;
  }

 private:
  cv::VideoCapture capture_;
  const CameraConfig config_;
  hal::Clock& clock_;
  int count_ = 0;
};

}  // namespace

hal::Result<std::unique_ptr<hal::Camera>> OpenVideoCaptureCamera(const CameraConfig& config,
                                                                 hal::Clock& clock) {
  // A missing device is our error to report, not OpenCV's warning on the terminal.
  const auto log_level = cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  cv::VideoCapture capture(config.device, cv::CAP_V4L2);
  cv::utils::logging::setLogLevel(log_level);
  if (!capture.isOpened()) {
    return hal::Status(hal::StatusCode::kUnavailable,
                       "no video capture device /dev/video" + std::to_string(config.device));
  }
  capture.set(cv::CAP_PROP_FRAME_WIDTH, config.width);
  capture.set(cv::CAP_PROP_FRAME_HEIGHT, config.height);
  if (config.exposure > hal::Duration::zero()) {
    capture.set(cv::CAP_PROP_AUTO_EXPOSURE, 1);  // V4L2: 1 = manual
    // V4L2's exposure_absolute is in units of 100 us.
    capture.set(cv::CAP_PROP_EXPOSURE, hal::ToSeconds(config.exposure) * 1e4);
  }
  const int width = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH));
  const int height = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT));
  if (width != config.width || height != config.height) {
    return hal::Status(hal::StatusCode::kUnavailable,
                       "/dev/video" + std::to_string(config.device) + " gives " +
                           std::to_string(width) + "x" + std::to_string(height) + ", not " +
                           std::to_string(config.width) + "x" + std::to_string(config.height));
  }
  return std::unique_ptr<hal::Camera>(
      std::make_unique<VideoCaptureCamera>(std::move(capture), config, clock));
}

}  // namespace otslam::pi
