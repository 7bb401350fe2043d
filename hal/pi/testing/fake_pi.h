// The Pi backend on fake kernel devices, as tests of it and of the servers in front of it use
// it: the real PiRobot (motor board, servos, ultrasonic, watchdog) on a FakeGpio and FakeClock.
#pragma once

#include <memory>

#include "hal/pi/pi_robot.h"
#include "hal/pi/testing/fake_gpio.h"

namespace otslam::pi::testing {

// Stands in for the camera device: `scene` if given, else 640x480 grey frames of a pattern that
// changes with the photo number; stamped on the clock; each capture costs `exposure` of robot
// time.
class FakeCamera : public hal::Camera {
 public:
  explicit FakeCamera(hal::Clock& clock, cv::Mat scene = {},
                      hal::Duration exposure = std::chrono::milliseconds(30))
      : clock_(clock), scene_(std::move(scene)), exposure_(exposure) {}
  hal::Result<hal::Photo> Capture() override;

 private:
  hal::Clock& clock_;
  cv::Mat scene_;
  hal::Duration exposure_;
  int count_ = 0;
};

// The K0073's config at full duty (no PWM thread, so the record of writes is exact); the
// camera is a FakeCamera.
PiConfig FullSpeedConfig();

struct FakePi {
  // Builds and starts the robot (servos to their initial angles), then clears the record.
  explicit FakePi(const PiConfig& config = FullSpeedConfig(), bool handle_signals = false,
                  std::unique_ptr<FakeClock> clock = std::make_unique<FakeClock>(),
                  cv::Mat scene = {});
  FakeClock* clock;
  FakeGpio* gpio;
  std::unique_ptr<PiRobot> robot;

  // The direction bytes latched into the motor board so far.
  std::vector<uint8_t> Latched() const { return LatchedBytes(gpio->Writes()); }
};

}  // namespace otslam::pi::testing
