// The camera's pan servo. Angles are radians, positive turns the camera left (counter-clockwise
// seen from above), zero looks along the robot's forward axis. How an angle becomes a pulse
// width is the backend's business (the thesis's mapping lives in the Pi backend).
#pragma once

#include "hal/status.h"

namespace otslam::hal {

struct PanRange {
  double min_rad = 0.0;
  double max_rad = 0.0;
};

class PanServo {
 public:
  virtual ~PanServo() = default;
  // Moves to `angle_rad` and returns once the servo has settled (the robot's clock advances).
  // Outside Range() it is refused with kInvalidArgument.
  virtual Status SetAngle(double angle_rad) = 0;
  // The last commanded angle (there is no feedback from a hobby servo).
  virtual double Angle() const = 0;
  virtual PanRange Range() const = 0;
};

}  // namespace otslam::hal
