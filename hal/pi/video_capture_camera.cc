// A V4L2 camera as a hal::Camera (declared in cameras.h), through OpenCV's VideoCapture in the
// module libotslam_video_capture.so (video_capture_api.h), loaded when the first one is opened.
#include <opencv2/imgproc.hpp>

#include "core/util/plugin.h"
#include "hal/pi/cameras.h"
#include "hal/pi/video_capture_api.h"

namespace otslam::pi {
namespace {

class VideoCaptureCamera : public hal::Camera {
 public:
  VideoCaptureCamera(const VideoCaptureApi& api, void* capture, const CameraConfig& config,
                     hal::Clock& clock)
      : api_(api), capture_(capture), config_(config), clock_(clock) {}
  ~VideoCaptureCamera() override { api_.close(capture_); }
  VideoCaptureCamera(const VideoCaptureCamera&) = delete;
  VideoCaptureCamera& operator=(const VideoCaptureCamera&) = delete;

  hal::Result<hal::Photo> Capture() override {
    cv::Mat frame;
    // V4L2 keeps a few frames queued: drop the stale ones so the photo is of now.
    for (int i = 0; i <= config_.flush_frames; ++i) {
      if (!api_.read(capture_, &frame)) {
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
  const VideoCaptureApi& api_;
  void* capture_;
  const CameraConfig config_;
  hal::Clock& clock_;
  int count_ = 0;
};

}  // namespace

hal::Result<std::unique_ptr<hal::Camera>> OpenVideoCaptureCamera(const CameraConfig& config,
                                                                 hal::Clock& clock) {
  const VideoCaptureApi* api = nullptr;
  try {
    api = static_cast<const VideoCaptureApi*>(util::PluginApi("video_capture"));
  } catch (const std::runtime_error& e) {
    return hal::Status(hal::StatusCode::kUnavailable, e.what());
  }
  std::string error;
  void* capture = api->open(
      config.device, config.width, config.height,
      config.exposure > hal::Duration::zero() ? hal::ToSeconds(config.exposure) : 0.0, &error);
  if (!capture) return hal::Status(hal::StatusCode::kUnavailable, error);
  return std::unique_ptr<hal::Camera>(
      std::make_unique<VideoCaptureCamera>(*api, capture, config, clock));
}

}  // namespace otslam::pi
