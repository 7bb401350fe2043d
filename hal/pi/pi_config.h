// Everything about the K0073's wiring and timing that the Pi backend needs, as data: the pins
// (line offsets on the GPIO chip = BCM numbers on a Pi), polarities, the motor board's
// shift-register bit layout, servo calibration, ultrasonic and camera settings. The defaults are
// the K0073's (vendor SDK C/src/motordriver.h, thesis eq. 3.15) and robots/k0073-pi.yaml
// spells them out; a file overrides any of them and is validated on load.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "hal/clock.h"

namespace otslam::pi {

using std::chrono_literals::operator""us;
using std::chrono_literals::operator""ms;
using std::chrono_literals::operator""s;

enum class Side { kLeft, kRight };

// One DC motor: its speed (enable) line and the two bits of the direction byte that drive it.
struct MotorConfig {
  std::string name{};
  Side side = Side::kLeft;
  int enable_line = 0;
  int forward_bit = 0;   // bit set in the direction byte to drive the motor forward
  int backward_bit = 0;  // ... backward; neither set: released (coasting)
  bool operator==(const MotorConfig&) const = default;
};

struct DriveConfig {
  // 74HC595 on the motor board: the direction byte is shifted in MSB first.
  int latch_line = 21;
  int clock_line = 20;
  int data_line = 16;
  hal::Duration shift_edge = 1us;  // between register edges
  std::vector<MotorConfig> motors = {
      {"M1", Side::kLeft, 5, 3, 2},
      {"M2", Side::kRight, 6, 4, 1},
      {"M3", Side::kLeft, 13, 5, 7},
      {"M4", Side::kRight, 19, 0, 6},
  };
  double pwm_hz = 100.0;  // software PWM on the enable lines (the vendor's rate)
  double duty = 0.5;      // of the timed primitives, in [0, 1] (the vendor's default speed)
  hal::Duration max_primitive = 10s;  // longer primitives (and raw duty held longer) are refused
  // The watchdog stops the motors this long after a primitive's end if its caller has not.
  hal::Duration watchdog_grace = 50ms;
  bool operator==(const DriveConfig&) const = default;
};

// A hobby servo driven by pulse width. Angles in radians, positive = left (docs/conventions.md).
struct ServoConfig {
  int line = 0;
  hal::Duration centre_pulse = 1410us;            // thesis eq. 3.15
  hal::Duration pulse_per_quarter_turn = 1010us;  // per +90 degrees; negative flips the sense
  hal::Duration min_pulse = 400us;
  hal::Duration max_pulse = 2420us;
  // Bit-banged like the vendor: `pulses` pulses, one per `period`, when the angle changes.
  int pulses = 3;
  hal::Duration period = 25ms;
  hal::Duration settle = 300ms;  // after the pulses, before SetAngle returns
  // When set (for example /sys/class/pwm/pwmchip0), the kernel's PWM drives the servo instead.
  std::filesystem::path sysfs_pwm_chip{};
  int sysfs_pwm_channel = 0;
  double initial_angle_rad = 0.0;  // commanded when the backend starts
  bool operator==(const ServoConfig&) const = default;
};

struct UltrasonicConfig {
  int trigger_line = 26;
  int echo_line = 23;
  hal::Duration trigger_pulse = 10us;
  double cm_per_echo_us = 0.017;            // vendor SDK: half the speed of sound
  int readings = 3;                         // the median is reported
  hal::Duration echo_start_timeout = 10ms;  // trigger end to echo start
  double max_range_m = 4.0;                 // a longer echo counts as none
  hal::Duration gap = 60ms;                 // between readings (the sensor's ring-down)
  bool operator==(const UltrasonicConfig&) const = default;
};

enum class CameraSource { kLibcamera, kVideoCapture, kNone };

struct CameraConfig {
  CameraSource source = CameraSource::kLibcamera;
  int device = 0;  // video-capture: /dev/videoN; libcamera: index in the camera list
  int width = 640;
  int height = 480;
  bool colour = false;         // false: 8-bit grey
  hal::Duration exposure{0};   // 0: automatic exposure
  double analogue_gain = 0.0;  // 0: automatic
  hal::Duration timeout = 2s;  // for one frame
  int flush_frames = 2;        // video-capture: stale frames dropped per photo
  bool operator==(const CameraConfig&) const = default;
};

struct PiConfig {
  std::string chip = "gpiochip0";  // name, /dev path, or label ("pinctrl-bcm2835")
  std::vector<int> active_low;     // lines whose logical level is inverted
  DriveConfig drive;
  ServoConfig pan{.line = 4};
  ServoConfig tilt{.line = 25};
  UltrasonicConfig ultrasonic;
  CameraConfig camera;
  bool operator==(const PiConfig&) const = default;

  // Checks ranges and that no line or direction bit is used twice.
  bool IsValid(std::string* error) const;
};

// Reads a pin config file; absent keys keep the K0073 defaults. Throws io::InputError naming the
// file, line and field on any bad value, unknown key or conflict.
PiConfig LoadPiConfig(const std::filesystem::path& file);
PiConfig ParsePiConfig(const std::string& yaml, const std::filesystem::path& origin);

}  // namespace otslam::pi
