// The robot as the core sees it: a bundle of the devices, all sharing one clock. The core
// takes a Robot& and cannot tell the simulator, the Raspberry Pi and a remote robot apart.
#pragma once

#include <string>

#include "hal/camera.h"
#include "hal/clock.h"
#include "hal/drive.h"
#include "hal/pan_servo.h"
#include "hal/range.h"

namespace otslam::hal {

class Robot {
 public:
  virtual ~Robot() = default;
  virtual std::string BackendName() const = 0;
  virtual Clock& clock() = 0;
  virtual Drive& drive() = 0;
  virtual PanServo& pan() = 0;
  virtual Camera& camera() = 0;
  virtual RangeSensor& range() = 0;
};

}  // namespace otslam::hal
