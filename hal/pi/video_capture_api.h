// What libotslam_video_capture.so (video_capture_module.cc) offers video_capture_camera.cc:
// OpenCV's VideoCapture on V4L2 behind function pointers (core/util/plugin.h), so that only a
// run with a USB camera loads OpenCV's video I/O and the GStreamer and FFmpeg libraries it
// brings.
#pragma once

#include <opencv2/core/mat.hpp>
#include <string>

namespace otslam::pi {

struct VideoCaptureApi {
  // /dev/video<device> giving width x height frames, with a manual exposure when exposure_s > 0;
  // nullptr with *error set when there is no such device or it refuses the size.
  void* (*open)(int device, int width, int height, double exposure_s, std::string* error);
  // The next frame (BGR or grey, as the camera gives it); false when none came.
  bool (*read)(void* capture, cv::Mat* frame);
  void (*close)(void* capture);
};

}  // namespace otslam::pi
