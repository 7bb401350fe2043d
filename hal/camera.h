// The robot's camera. A capture is blocking and costs robot time (exposure and transfer).
#pragma once

#include <opencv2/core/mat.hpp>

#include "hal/clock.h"

namespace otslam::hal {

struct Photo {
  cv::Mat image;      // owned; 8-bit grey (CV_8UC1) or BGR (CV_8UC3)
  Timestamp stamp{};  // robot clock at the middle of the exposure
  int number = 0;     // 1, 2, 3 ... in capture order since the backend started
};

class Camera {
 public:
  virtual ~Camera() = default;
  virtual Result<Photo> Capture() = 0;
};

}  // namespace otslam::hal
