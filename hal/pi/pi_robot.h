// The K0073 as a hal::Robot: motors, camera servos, ultrasonic and camera on the Pi's GPIO,
// with the safety net around them (watchdog thread, SIGINT/SIGTERM, stop at exit). OpenPiRobot
// builds it on the real devices; tests build it on fakes with the same code.
#pragma once

#include <atomic>
#include <memory>

#include "hal/pi/gpio.h"
#include "hal/pi/motor_board.h"
#include "hal/pi/pi_config.h"
#include "hal/pi/pi_drive.h"
#include "hal/pi/servo.h"
#include "hal/pi/ultrasonic.h"
#include "hal/pi/watchdog.h"
#include "hal/registry.h"
#include "hal/robot.h"

namespace otslam::pi {

class PiRobot : public hal::Robot {
 public:
  struct Devices {
    std::unique_ptr<hal::Clock> clock;
    std::unique_ptr<Gpio> gpio;
    std::unique_ptr<hal::Camera> camera;  // null: Capture says kUnavailable
    std::optional<SysfsPwm> pan_pwm;      // the pan servo on the kernel's PWM, when configured
    std::optional<SysfsPwm> tilt_pwm;
  };
  // Takes the devices; stops the motors and sets the servos to their initial angles.
  // `handle_signals`: install the SIGINT/SIGTERM stop (one robot per process).
  PiRobot(const PiConfig& config, Devices devices, bool handle_signals);
  ~PiRobot() override;  // stops the motors

  // Sets the servos to their initial angles (part of opening the robot).
  hal::Status Start();

  std::string BackendName() const override { return "pi"; }
  hal::Clock& clock() override { return *clock_; }
  hal::Drive& drive() override { return *drive_; }
  hal::PanServo& pan() override { return *pan_; }
  hal::Camera& camera() override;
  hal::RangeSensor& range() override { return *ultrasonic_; }

  Servo& tilt() { return *tilt_; }
  Watchdog& watchdog() { return *watchdog_; }
  bool stop_requested() const { return stop_requested_.load(); }

 private:
  class NoCamera;

  std::atomic<bool> stop_requested_{false};
  std::unique_ptr<hal::Clock> clock_;
  std::unique_ptr<Gpio> gpio_;
  std::unique_ptr<hal::Camera> camera_;
  std::unique_ptr<MotorBoard> board_;
  std::unique_ptr<Watchdog> watchdog_;
  std::unique_ptr<StopSignals> signals_;
  std::unique_ptr<PiDrive> drive_;
  std::unique_ptr<Servo> pan_;
  std::unique_ptr<Servo> tilt_;
  std::unique_ptr<Ultrasonic> ultrasonic_;
  double initial_pan_ = 0.0;
  double initial_tilt_ = 0.0;
};

// Every line the config uses, for requesting them from the chip.
std::vector<int> OutputLines(const PiConfig& config);

// The `pi` backend: `options.config` is the pin config file (empty: the K0073's defaults).
// Throws io::InputError for a bad config file.
hal::Result<std::unique_ptr<hal::Robot>> OpenPiRobot(const hal::BackendOptions& options);

}  // namespace otslam::pi
