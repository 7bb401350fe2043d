// The wheels as the thesis drives them: a timed primitive runs for a duration and then stops
// (the robot has no encoders; motion is controlled by time alone). Raw per-side duty is there
// for closed-loop work beyond the thesis.
#pragma once

#include "hal/clock.h"

namespace otslam::hal {

// Values are the thesis's command codes (Table 3.1), so logs and the robot protocol agree.
enum class Motion {
  kTurnLeft = 0,  // in place: left side backward, right side forward
  kForward = 1,
  kTurnRight = 2,  // in place: left side forward, right side backward
  kBackward = 3,
  kStop = 5,
  kArcLeft = 20,   // left side released, right side forward
  kArcRight = 21,  // right side released, left side forward
};

const char* MotionName(Motion motion);

class Drive {
 public:
  virtual ~Drive() = default;
  // Runs `motion` for `duration`, then stops the motors, and returns. Blocking: the robot's
  // clock advances by `duration` (plus whatever the backend needs to stop). The robot may still
  // be coasting on return; the next wait lets it settle. kStop with any duration just stops.
  // A duration longer than the backend's configured maximum is refused (kInvalidArgument).
  virtual Status Run(Motion motion, Duration duration) = 0;
  // Sets each side's duty in [-1, 1] (positive drives forward) and returns at once; the wheels
  // keep that duty until the next call, Run or Stop. Time passes only in Clock waits.
  virtual Status SetWheelDuty(double left, double right) = 0;
  virtual Status Stop() = 0;
};

}  // namespace otslam::hal
