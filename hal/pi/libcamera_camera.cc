// The Pi camera through libcamera (declared in cameras.h). Written against Debian 12's
// libcamera 0.0.3 and kept to the parts of the API that newer releases (Raspberry Pi OS ships
// its own) still have; nothing here has run on a real camera yet (README "On the robot").
#include <libcamera/libcamera.h>
#include <sys/mman.h>

#include <condition_variable>
#include <map>
#include <mutex>
#include <vector>

#include "hal/pi/cameras.h"
#include "hal/pi/frame_convert.h"

namespace otslam::pi {
namespace {

namespace lc = libcamera;

hal::Status Unavailable(const std::string& what) {
  return hal::Status(hal::StatusCode::kUnavailable, "libcamera: " + what);
}

// One mapped plane of a frame buffer (packed 24-bit pixels live in the first plane).
struct Mapping {
  uint8_t* data = nullptr;
  size_t length = 0;  // of the mapping, from offset 0 of the dmabuf
  size_t offset = 0;  // of the plane in it
};

class LibcameraCamera : public hal::Camera {
 public:
  LibcameraCamera(const CameraConfig& config, const MonotonicClock& clock)
      : config_(config), clock_(clock) {}

  ~LibcameraCamera() override {
    if (started_) camera_->stop();
    if (camera_) {
      camera_->requestCompleted.disconnect(this);
      camera_->release();
    }
    for (auto& [buffer, maps] : mappings_) {
      for (const Mapping& map : maps) munmap(map.data, map.length);
    }
    requests_.clear();
    allocator_.reset();
    camera_.reset();
    if (manager_) manager_->stop();
  }

  hal::Status Start() {
    manager_ = std::make_unique<lc::CameraManager>();
    if (manager_->start() != 0) return Unavailable("the camera manager does not start");
    const auto cameras = manager_->cameras();
    if (config_.device >= static_cast<int>(cameras.size())) {
      return Unavailable("no camera " + std::to_string(config_.device) + " (" +
                         std::to_string(cameras.size()) + " found; is the camera enabled?)");
    }
    camera_ = cameras[config_.device];
    if (camera_->acquire() != 0) return Unavailable(camera_->id() + " is in use");

    configuration_ = camera_->generateConfiguration({lc::StreamRole::Viewfinder});
    if (!configuration_) return Unavailable("no viewfinder configuration");
    lc::StreamConfiguration& stream = configuration_->at(0);
    stream.size = lc::Size(config_.width, config_.height);
    stream.pixelFormat = lc::formats::RGB888;  // bytes B, G, R: OpenCV's order
    stream.bufferCount = 2;
    if (configuration_->validate() == lc::CameraConfiguration::Invalid) {
      return Unavailable("the configuration is invalid");
    }
    if (stream.size != lc::Size(config_.width, config_.height)) {
      return Unavailable("the camera offers " + stream.size.toString() + ", not " +
                         std::to_string(config_.width) + "x" + std::to_string(config_.height));
    }
    if (stream.pixelFormat == lc::formats::RGB888) {
      order_ = ByteOrder::kBgr;
    } else if (stream.pixelFormat == lc::formats::BGR888) {
      order_ = ByteOrder::kRgb;
    } else {
      return Unavailable("no 24-bit RGB format (offered " + stream.pixelFormat.toString() + ")");
    }
    if (camera_->configure(configuration_.get()) != 0) return Unavailable("configure failed");
    stride_ = stream.stride;

    stream_ = stream.stream();
    allocator_ = std::make_unique<lc::FrameBufferAllocator>(camera_);
    if (allocator_->allocate(stream_) < 0) return Unavailable("cannot allocate buffers");
    for (const auto& buffer : allocator_->buffers(stream_)) {
      std::vector<Mapping>& maps = mappings_[buffer.get()];
      for (const lc::FrameBuffer::Plane& plane : buffer->planes()) {
        Mapping map;
        map.offset = plane.offset;
        map.length = plane.offset + plane.length;
        void* data = mmap(nullptr, map.length, PROT_READ, MAP_SHARED, plane.fd.get(), 0);
        if (data == MAP_FAILED) return Unavailable("cannot map a frame buffer");
        map.data = static_cast<uint8_t*>(data);
        maps.push_back(map);
      }
      if (maps.empty()) return Unavailable("a frame buffer without planes");
      std::unique_ptr<lc::Request> request = camera_->createRequest();
      if (!request || request->addBuffer(stream_, buffer.get()) != 0) {
        return Unavailable("cannot create a request");
      }
      requests_.push_back(std::move(request));
    }
    camera_->requestCompleted.connect(this, &LibcameraCamera::OnRequestCompleted);
    if (camera_->start() != 0) return Unavailable("the camera does not start");
    started_ = true;
    return {};
  }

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
  static hal::Status Failure(hal::StatusCode code, const std::string& what) {
    return hal::Status(code, "libcamera: " + what);
  }

  hal::Result<hal::Photo> CaptureOne() {
    lc::Request* request = requests_[next_++ % requests_.size()].get();
    request->reuse(lc::Request::ReuseBuffers);
    if (config_.exposure > hal::Duration::zero()) {
      request->controls().set(lc::controls::AeEnable, false);
      request->controls().set(
          lc::controls::ExposureTime,
          static_cast<int32_t>(
              std::chrono::duration_cast<std::chrono::microseconds>(config_.exposure).count()));
    }
    if (config_.analogue_gain > 0.0) {
      request->controls().set(lc::controls::AnalogueGain,
                              static_cast<float>(config_.analogue_gain));
    }
    {
      std::lock_guard lock(mutex_);
      completed_ = nullptr;
    }
    if (camera_->queueRequest(request) != 0) {
      return Failure(hal::StatusCode::kDeviceError, "cannot queue a request");
    }
    std::unique_lock lock(mutex_);
    if (!done_.wait_for(lock, config_.timeout, [this] { return completed_ != nullptr; })) {
      return Failure(hal::StatusCode::kTimeout, "no frame within the timeout");
    }
    if (completed_->status() != lc::Request::RequestComplete) {
      return Failure(hal::StatusCode::kDeviceError, "the request was cancelled");
    }
    const lc::FrameBuffer* buffer = completed_->findBuffer(stream_);
    const Mapping& map = mappings_.at(buffer).front();
    hal::Photo photo;
    photo.image = ConvertFrame(map.data + map.offset, config_.width, config_.height, stride_,
                               order_, config_.colour);
    // The buffer's timestamp is CLOCK_MONOTONIC at the start of the frame; the HAL wants the
    // middle of the exposure.
    hal::Duration exposure = config_.exposure;
    if (auto seen = completed_->metadata().get(lc::controls::ExposureTime)) {
      exposure = std::chrono::microseconds(*seen);
    }
    photo.stamp =
        clock_.FromMonotonic(std::chrono::nanoseconds(buffer->metadata().timestamp)) + exposure / 2;
    return photo;
  }

  void OnRequestCompleted(lc::Request* request) {
    {
      std::lock_guard lock(mutex_);
      completed_ = request;
    }
    done_.notify_all();
  }

  const CameraConfig config_;
  const MonotonicClock& clock_;
  std::unique_ptr<lc::CameraManager> manager_;
  std::shared_ptr<lc::Camera> camera_;
  std::unique_ptr<lc::CameraConfiguration> configuration_;
  std::unique_ptr<lc::FrameBufferAllocator> allocator_;
  lc::Stream* stream_ = nullptr;
  std::vector<std::unique_ptr<lc::Request>> requests_;
  std::map<const lc::FrameBuffer*, std::vector<Mapping>> mappings_;
  ByteOrder order_ = ByteOrder::kBgr;
  size_t stride_ = 0;
  bool started_ = false;
  size_t next_ = 0;
  int count_ = 0;
  std::mutex mutex_;
  std::condition_variable done_;
  lc::Request* completed_ = nullptr;
};

}  // namespace

hal::Result<std::unique_ptr<hal::Camera>> OpenLibcameraCamera(const CameraConfig& config,
                                                              const MonotonicClock& clock) {
  auto camera = std::make_unique<LibcameraCamera>(config, clock);
  if (hal::Status s = camera->Start(); !s.ok()) return s;
  return std::unique_ptr<hal::Camera>(std::move(camera));
}

}  // namespace otslam::pi
