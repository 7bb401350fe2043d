#include "hal/pi/frame_convert.h"

#include <opencv2/imgproc.hpp>

namespace otslam::pi {

cv::Mat ConvertFrame(const uint8_t* data, int width, int height, size_t stride, ByteOrder order,
                     bool colour) {
  // A view of the buffer (no copy), then one conversion that writes the owned result.
  const cv::Mat view(height, width, CV_8UC3, const_cast<uint8_t*>(data), stride);
  cv::Mat out;
  if (colour) {
    if (order == ByteOrder::kRgb) {
      cv::cvtColor(view, out, cv::COLOR_RGB2BGR);
    } else {
      view.copyTo(out);
    }
  } else {
    cv::cvtColor(view, out, order == ByteOrder::kRgb ? cv::COLOR_RGB2GRAY : cv::COLOR_BGR2GRAY);
  }
  return out;
}

}  // namespace otslam::pi
