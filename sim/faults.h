// Faults a real robot meets, injected by the simulator behind the HAL so that the core meets
// them exactly as it would on the Pi: echoes lost or made up, photos that never come, come
// back black or come blurred by motion, a lamp's glare or a shadow over a marker, a poster that
// looks like a marker, one side of the drive running slower (or stalled), a battery that sags
// during the run, a pan servo that does not settle where it was sent. A scenario names them in its
// `faults:` section (scenarios/README.md). Each kind of fault draws from its own generator
// (sim/random_streams.h), seeded from the run's seed, so that a run with a fault takes the same
// noise and motions as the run without it.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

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
  // Per capture, drawn apart from the two above: the frame is smeared along a line of
  // `blur_length_px` pixels in a direction uniform in [0, 180) degrees (the robot still shaking
  // from its motion, or a long exposure in dim light).
  double blurred_photo_probability = 0.0;
  double blur_length_px = 8.0;
};

// Light the world file does not describe, over given world markers (by their names in the
// world file): a lamp's reflection on the glossy print that saturates part of it, or the
// shadow of something standing between a lamp and the marker, over part of it. Both stay on
// the marker whatever the camera's view (photo_faults.h draws them).
struct LightingFaults {
  std::vector<std::string> glare_markers;
  std::vector<std::string> shadow_markers;
};

// A print on a wall that looks like a marker but is none: a black square and a white triangle,
// as the markers are, which the map must never take for one.
struct Poster {
  enum class Shape {
    kPlay,       // a "play" sign: the triangle points right and does not touch the square's centre
    kForeign,    // a marker of another set: the triangle from the centre, an order type none of
                 // the four (the detector's ID 5)
    kLookalike,  // the same, its six points of ID 3's order type but its triangle not ID 3's
  };
  Shape shape = Shape::kPlay;
  std::string beside;   // the world marker whose surface it hangs on (its name)
  double offset_m = 0;  // from that marker's centre along the surface (marker +x: to the right)
  double side_m = 0.10;
};

struct DriveFaults {
  // Each side's speed and force as a fraction of what the model gives: 0.8 is a worn gearbox,
  // 0 a stalled side.
  double left_speed_factor = 1.0;
  double right_speed_factor = 1.0;
  // A side's wheels rub on something, newtons against the motion of their contact points: a
  // wheel touching a wall it runs along, a bent fender on a tyre (SkidSteer::SetScrape).
  double left_scrape_n = 0.0;
  double right_scrape_n = 0.0;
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
  LightingFaults lighting;
  std::vector<Poster> posters;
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
  // The smear the next photo takes: its direction, radians (none: sharp). Drawn from its own
  // stream, so blur leaves the dropped and black photos where they were.
  std::optional<double> NextBlur();
  // Where the servo really ends for a move to `target_rad`.
  double ServoEnd(double target_rad);

 private:
  FaultOptions options_;
  std::mt19937_64 echo_rng_;
  std::mt19937_64 photo_rng_;
  std::mt19937_64 servo_rng_;
  std::mt19937_64 blur_rng_;
};

}  // namespace otslam::sim
