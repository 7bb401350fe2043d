// The module libotslam_image_codecs.so: OpenCV's image codecs for io/image_file.h, in a shared
// object of its own so that only the commands that read or write image files load them.
#include <opencv2/imgcodecs.hpp>

#include "core/io/image_codecs_api.h"

namespace {

cv::Mat Read(const std::string& file, int imread_flags) { return cv::imread(file, imread_flags); }

bool Write(const std::string& file, const cv::Mat& image) {
  try {
    return cv::imwrite(file, image);
  } catch (const cv::Exception&) {  // an extension OpenCV has no writer for
    return false;
  }
}

constexpr otslam::io::ImageCodecsApi kApi{Read, Write};

}  // namespace

extern "C" __attribute__((visibility("default"))) const void* otslam_image_codecs_api() {
  return &kApi;
}
