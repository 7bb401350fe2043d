// Faults a real robot meets, injected by the simulator behind the HAL so that the core meets
// them exactly as it would on the Pi: echoes lost or made up, photos that never come or come
// back black, one side of the drive running slower (or stalled), a battery that sags during the
// run, a pan servo that does not settle where it was sent. A scenario names them in its
// `faults:` section (scenarios/README.md). Each kind of fault draws from its own generator
// (sim/random_streams.h), seeded from the run's seed, so that a run with a fault takes the same
// noise and motions as the run without it.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>

#include "core/io/yaml_fields.h"

namespace otslam::sim {

struct UltrasonicFaults {
  double missed_echo_probability = 0.0;    // per reading: no echo although something is in range
  double spurious_echo_probability = 0.0;  // per reading: an echo from nothing at all
  double spurious_min_m = 0.05;            // where a spurious echo seems to come from: uniform
  double spurious_max_m = 0.25;            // in [min, max] metres
};

struct CameraFaults {
  double dropped_photo_probability = 0.0;  // per capture: no frame (the HAL says kTimeout)
  double black_photo_probability = 0.0;    // per capture: a frame, all black
};

struct DriveFaults {
  // Each side's speed and force as a fraction of what the model gives: 0.8 is a worn gearbox,
  // 0 a stalled side.
  double left_speed_factor = 1.0;
  double right_speed_factor = 1.0;
};

struct BatteryFaults {
  double sag_per_minute = 0.0;  // state of charge lost per minute of robot time, beyond the draw
};

struct ServoFaults {
  double jitter_sd_rad = 0.0;  // each move ends off its target by N(0, sd^2) (file: degrees)
};

struct FaultOptions {
  UltrasonicFaults ultrasonic;
  CameraFaults camera;
  DriveFaults drive;
  BatteryFaults battery;
  ServoFaults servo;

  bool IsValid(std::string* error) const;
};

// The `faults:` section of a scenario file; throws io::InputError naming the field.
FaultOptions LoadFaultOptions(const io::YamlField& section);

// Decides, reading by reading and photo by photo, whether a fault strikes. Every query draws
// the same numbers whatever the options, so changing one probability does not move the others'
// draws.
class FaultInjector {
 public:
  FaultInjector(const FaultOptions& options, std::uint64_t seed);

  const FaultOptions& options() const { return options_; }
  // The reading the sensor gives for a true echo at `echo_m` (none: nothing in range).
  std::optional<double> Echo(std::optional<double> echo_m);
  enum class PhotoFault { kNone, kDropped, kBlack };
  PhotoFault NextPhoto();
  // Where the servo really ends for a move to `target_rad`.
  double ServoEnd(double target_rad);

 private:
  FaultOptions options_;
  std::mt19937_64 echo_rng_;
  std::mt19937_64 photo_rng_;
  std::mt19937_64 servo_rng_;
};

}  // namespace otslam::sim
