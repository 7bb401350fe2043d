// What libotslam_image_codecs.so (image_codecs_module.cc) offers io/image_file.cc: OpenCV's
// imread and imwrite, behind function pointers (core/util/plugin.h).
#pragma once

#include <opencv2/core/mat.hpp>
#include <string>

namespace otslam::io {

struct ImageCodecsApi {
  cv::Mat (*read)(const std::string& file, int imread_flags);
  bool (*write)(const std::string& file, const cv::Mat& image);
};

}  // namespace otslam::io
