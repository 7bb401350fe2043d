#include "hal/drive.h"

namespace otslam::hal {

const char* MotionName(Motion motion) {
  switch (motion) {
    case Motion::kTurnLeft:
      return "turn-left";
    case Motion::kForward:
      return "forward";
    case Motion::kTurnRight:
      return "turn-right";
    case Motion::kBackward:
      return "backward";
    case Motion::kStop:
      return "stop";
    case Motion::kArcLeft:
      return "arc-left";
    case Motion::kArcRight:
      return "arc-right";
  }
  return "unknown";
}

}  // namespace otslam::hal
