// The Pi camera as a hal::Camera (declared in cameras.h), through libcamera in the module
// libotslam_libcamera.so (libcamera_api.h), loaded when the first one is opened.
#include <chrono>

#include "core/util/plugin.h"
#include "hal/pi/cameras.h"
#include "hal/pi/libcamera_api.h"

namespace otslam::pi {
namespace {

hal::Status Failure(hal::StatusCode code, const std::string& what) {
  return hal::Status(code, "libcamera: " + what);
}

class LibcameraCamera : public hal::Camera {
 public:
  LibcameraCamera(const LibcameraApi& api, void* camera, const CameraConfig& config,
                  const MonotonicClock& clock)
      : api_(api), camera_(camera), config_(config), clock_(clock) {}
  ~LibcameraCamera() override { api_.close(camera_); }
  LibcameraCamera(const LibcameraCamera&) = delete;
  LibcameraCamera& operator=(const LibcameraCamera&) = delete;

  hal::Result<hal::Photo> Capture() override {
    // The first frames after a start or an exposure change are dropped like stale V4L2 frames.
    hal::Result<hal::Photo> photo = Failure(hal::StatusCode::kTimeout, "no frame");
    for (int i = 0; i <= config_.flush_frames; ++i) {
      photo = CaptureOne();
      if (!photo.ok()) return photo;
    }
    photo->number = ++count_;
    return photo;
  }

 private:
  hal::Result<hal::Photo> CaptureOne() {
    using std::chrono::duration_cast;
    const int64_t exposure_us = duration_cast<std::chrono::microseconds>(config_.exposure).count();
    const int64_t timeout_ms = duration_cast<std::chrono::milliseconds>(config_.timeout).count();
    LibcameraFrame frame;
    std::string error;
    switch (api_.capture(camera_, exposure_us, config_.analogue_gain, timeout_ms, &frame, &error)) {
      case LibcameraOutcome::kOk:
        break;
      case LibcameraOutcome::kTimeout:
        return Failure(hal::StatusCode::kTimeout, error);
      case LibcameraOutcome::kDeviceError:
        return Failure(hal::StatusCode::kDeviceError, error);
    }
    hal::Photo photo;
    photo.image = ConvertFrame(frame.data, config_.width, config_.height, frame.stride, frame.order,
                               config_.colour);
    // The buffer's timestamp is CLOCK_MONOTONIC at the start of the frame; the HAL wants the
    // middle of the exposure.
    const hal::Duration exposure = frame.exposure_us > 0
                                       ? hal::Duration(std::chrono::microseconds(frame.exposure_us))
                                       : config_.exposure;
    photo.stamp = clock_.FromMonotonic(std::chrono::nanoseconds(frame.timestamp_ns)) + exposure / 2;
    return photo;
  }

  const LibcameraApi& api_;
  void* camera_;
  const CameraConfig config_;
  const MonotonicClock& clock_;
  int count_ = 0;
};

}  // namespace

hal::Result<std::unique_ptr<hal::Camera>> OpenLibcameraCamera(const CameraConfig& config,
                                                              const MonotonicClock& clock) {
  const LibcameraApi* api = nullptr;
  try {
    api = static_cast<const LibcameraApi*>(util::PluginApi("libcamera"));
  } catch (const std::runtime_error& e) {
    return hal::Status(hal::StatusCode::kUnavailable, e.what());
  }
  std::string error;
  void* camera = api->open(config.device, config.width, config.height, &error);
  if (!camera) return Failure(hal::StatusCode::kUnavailable, error);
  return std::unique_ptr<hal::Camera>(
      std::make_unique<LibcameraCamera>(*api, camera, config, clock));
}

}  // namespace otslam::pi
