// The robot's camera sources behind hal::Camera: the Pi camera through libcamera (the K0073's
// camera on the CSI connector), or any V4L2 camera through OpenCV's VideoCapture (a USB camera,
// as the thesis used looking down on the arena to measure the robot's motion). Both give
// 640x480 8-bit grey or BGR images by default, numbered 1, 2, 3 ... and stamped on the robot
// clock.
#pragma once

#include <memory>

#include "hal/camera.h"
#include "hal/pi/monotonic_clock.h"
#include "hal/pi/pi_config.h"

namespace otslam::pi {

// The `config.device`-th camera libcamera lists; kUnavailable when there is none (not a Pi,
// camera not enabled, libcamera-ipa missing) or it refuses the size and format.
hal::Result<std::unique_ptr<hal::Camera>> OpenLibcameraCamera(const CameraConfig& config,
                                                              const MonotonicClock& clock);

// /dev/video<config.device> through OpenCV (V4L2). Usable on any Linux machine, also as the
// overhead camera of a characterisation run.
hal::Result<std::unique_ptr<hal::Camera>> OpenVideoCaptureCamera(const CameraConfig& config,
                                                                 hal::Clock& clock);

}  // namespace otslam::pi
