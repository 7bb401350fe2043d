// The thesis's timed primitives on the real motor board: set the direction byte and the duty,
// wait the duration on the robot clock, stop. Around that sit the safety rules: a primitive
// longer than the configured maximum is refused, any error stops the motors, the watchdog stops
// them if the wait overruns, and after a stop request every motion is refused.
#pragma once

#include <atomic>

#include "hal/drive.h"
#include "hal/pi/motor_board.h"
#include "hal/pi/watchdog.h"

namespace otslam::pi {

class PiDrive : public hal::Drive {
 public:
  PiDrive(MotorBoard& board, hal::Clock& clock, Watchdog& watchdog, DriveConfig config,
          const std::atomic<bool>& stop_requested);

  hal::Status Run(hal::Motion motion, hal::Duration duration) override;
  // Held at most max_primitive: the watchdog stops the wheels then unless called again.
  hal::Status SetWheelDuty(double left, double right) override;
  hal::Status Stop() override;

 private:
  hal::Status Refuse(hal::StatusCode code, const std::string& why);
  hal::Status CheckNotStopped() const;
  hal::Status WaitUnlessStopped(hal::Timestamp end);

  MotorBoard& board_;
  hal::Clock& clock_;
  Watchdog& watchdog_;
  const DriveConfig config_;
  const std::atomic<bool>& stop_requested_;
};

}  // namespace otslam::pi
