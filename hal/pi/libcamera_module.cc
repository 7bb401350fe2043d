// The module libotslam_libcamera.so: the Pi camera through libcamera for libcamera_camera.cc
// (libcamera_api.h), in a shared object of its own so that only a run that opens the Pi camera
// loads libcamera. Written against Debian 12's libcamera 0.0.3 and kept to the parts of the API
// that newer releases (Raspberry Pi OS ships its own) still have; nothing here has run on a real
// camera yet (docs/raspberry-pi.md).
#include <libcamera/libcamera.h>
#include <sys/mman.h>

#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "hal/pi/libcamera_api.h"

namespace {

namespace lc = libcamera;
using otslam::pi::ByteOrder;
using otslam::pi::LibcameraFrame;
using otslam::pi::LibcameraOutcome;

// One mapped plane of a frame buffer (packed 24-bit pixels live in the first plane).
struct Mapping {
  uint8_t* data = nullptr;
  size_t length = 0;  // of the mapping, from offset 0 of the dmabuf
  size_t offset = 0;  // of the plane in it
};

class Session {
 public:
  ~Session() {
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

  // Empty when the camera streams; else why not.
  std::string Start(int device, int width, int height) {
    manager_ = std::make_unique<lc::CameraManager>();
    if (manager_->start() != 0) return "the camera manager does not start";
    const auto cameras = manager_->cameras();
    if (device >= static_cast<int>(cameras.size())) {
      return "no camera " + std::to_string(device) + " (" + std::to_string(cameras.size()) +
             " found; is the camera enabled?)";
    }
    camera_ = cameras[device];
    if (camera_->acquire() != 0) return camera_->id() + " is in use";

    configuration_ = camera_->generateConfiguration({lc::StreamRole::Viewfinder});
    if (!configuration_) return "no viewfinder configuration";
    lc::StreamConfiguration& stream = configuration_->at(0);
    stream.size = lc::Size(width, height);
    stream.pixelFormat = lc::formats::RGB888;  // bytes B, G, R: OpenCV's order
    stream.bufferCount = 2;
    if (configuration_->validate() == lc::CameraConfiguration::Invalid) {
      return "the configuration is invalid";
    }
    if (stream.size != lc::Size(width, height)) {
      return "the camera offers " + stream.size.toString() + ", not " + std::to_string(width) +
             "x" + std::to_string(height);
    }
    if (stream.pixelFormat == lc::formats::RGB888) {
      order_ = ByteOrder::kBgr;
    } else if (stream.pixelFormat == lc::formats::BGR888) {
      order_ = ByteOrder::kRgb;
    } else {
      return "no 24-bit RGB format (offered " + stream.pixelFormat.toString() + ")";
    }
    if (camera_->configure(configuration_.get()) != 0) return "configure failed";
    stride_ = stream.stride;

    stream_ = stream.stream();
    allocator_ = std::make_unique<lc::FrameBufferAllocator>(camera_);
    if (allocator_->allocate(stream_) < 0) return "cannot allocate buffers";
    for (const auto& buffer : allocator_->buffers(stream_)) {
      std::vector<Mapping>& maps = mappings_[buffer.get()];
      for (const lc::FrameBuffer::Plane& plane : buffer->planes()) {
        Mapping map;
        map.offset = plane.offset;
        map.length = plane.offset + plane.length;
        void* data = mmap(nullptr, map.length, PROT_READ, MAP_SHARED, plane.fd.get(), 0);
        if (data == MAP_FAILED) return "cannot map a frame buffer";
        map.data = static_cast<uint8_t*>(data);
        maps.push_back(map);
      }
      if (maps.empty()) return "a frame buffer without planes";
      std::unique_ptr<lc::Request> request = camera_->createRequest();
      if (!request || request->addBuffer(stream_, buffer.get()) != 0) {
        return "cannot create a request";
      }
      requests_.push_back(std::move(request));
    }
    camera_->requestCompleted.connect(this, &Session::OnRequestCompleted);
    if (camera_->start() != 0) return "the camera does not start";
    started_ = true;
    return {};
  }

  LibcameraOutcome Capture(int64_t exposure_us, double analogue_gain, int64_t timeout_ms,
                           LibcameraFrame* frame, std::string* error) {
    lc::Request* request = requests_[next_++ % requests_.size()].get();
    request->reuse(lc::Request::ReuseBuffers);
    if (exposure_us > 0) {
      request->controls().set(lc::controls::AeEnable, false);
      request->controls().set(lc::controls::ExposureTime, static_cast<int32_t>(exposure_us));
    }
    if (analogue_gain > 0.0) {
      request->controls().set(lc::controls::AnalogueGain, static_cast<float>(analogue_gain));
    }
    {
      std::lock_guard lock(mutex_);
      completed_ = nullptr;
    }
    if (camera_->queueRequest(request) != 0) {
      *error = "cannot queue a request";
      return LibcameraOutcome::kDeviceError;
    }
    std::unique_lock lock(mutex_);
    if (!done_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
                        [this] { return completed_ != nullptr; })) {
      *error = "no frame within the timeout";
      return LibcameraOutcome::kTimeout;
    }
    if (completed_->status() != lc::Request::RequestComplete) {
      *error = "the request was cancelled";
      return LibcameraOutcome::kDeviceError;
    }
    const lc::FrameBuffer* buffer = completed_->findBuffer(stream_);
    const Mapping& map = mappings_.at(buffer).front();
    frame->data = map.data + map.offset;
    frame->stride = stride_;
    frame->order = order_;
    frame->timestamp_ns = static_cast<int64_t>(buffer->metadata().timestamp);
    frame->exposure_us = 0;
    if (auto seen = completed_->metadata().get(lc::controls::ExposureTime)) {
      frame->exposure_us = *seen;
    }
    return LibcameraOutcome::kOk;
  }

 private:
  void OnRequestCompleted(lc::Request* request) {
    {
      std::lock_guard lock(mutex_);
      completed_ = request;
    }
    done_.notify_all();
  }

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
  std::mutex mutex_;
  std::condition_variable done_;
  lc::Request* completed_ = nullptr;
};

void* Open(int device, int width, int height, std::string* error) {
  auto session = std::make_unique<Session>();
  *error = session->Start(device, width, height);
  return error->empty() ? session.release() : nullptr;
}

LibcameraOutcome Capture(void* camera, int64_t exposure_us, double analogue_gain,
                         int64_t timeout_ms, LibcameraFrame* frame, std::string* error) {
  return static_cast<Session*>(camera)->Capture(exposure_us, analogue_gain, timeout_ms, frame,
                                                error);
}

void Close(void* camera) { delete static_cast<Session*>(camera); }

constexpr otslam::pi::LibcameraApi kApi{Open, Capture, Close};

}  // namespace

extern "C" __attribute__((visibility("default"))) const void* otslam_libcamera_api() {
  return &kApi;
}
