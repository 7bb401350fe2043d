// What libotslam_libcamera.so (libcamera_module.cc) offers libcamera_camera.cc: the Pi camera
// through libcamera behind function pointers (core/util/plugin.h), so that only a run that opens
// the Pi camera loads libcamera and the libraries it brings (LTTng tracing, which starts
// threads of its own, GnuTLS, libdw, libudev: about 20).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "hal/pi/frame_convert.h"

namespace otslam::pi {

// A captured frame, still in the camera's buffer: valid until the next capture or close.
struct LibcameraFrame {
  const uint8_t* data = nullptr;  // the first plane's packed 24-bit pixels
  size_t stride = 0;              // bytes between rows
  ByteOrder order = ByteOrder::kBgr;
  int64_t timestamp_ns = 0;  // CLOCK_MONOTONIC at the start of the frame
  int64_t exposure_us = 0;   // as the camera reports it; 0 when it does not
};

enum class LibcameraOutcome { kOk, kTimeout, kDeviceError };

struct LibcameraApi {
  // The device-th camera libcamera lists, streaming width x height 24-bit frames; nullptr with
  // *error set when there is none or it refuses the size and format.
  void* (*open)(int device, int width, int height, std::string* error);
  // One frame with the given exposure (automatic when 0) and analogue gain (automatic when 0),
  // waiting at most timeout_ms; *error says why when the outcome is not kOk.
  LibcameraOutcome (*capture)(void* camera, int64_t exposure_us, double analogue_gain,
                              int64_t timeout_ms, LibcameraFrame* frame, std::string* error);
  void (*close)(void* camera);
};

}  // namespace otslam::pi
