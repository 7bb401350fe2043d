#include "sim/faults.h"

#include <cmath>
#include <numbers>

#include "sim/random_streams.h"

namespace otslam::sim {

bool FaultOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  for (double p : {ultrasonic.missed_echo_probability, ultrasonic.spurious_echo_probability,
                   camera.dropped_photo_probability, camera.black_photo_probability,
                   camera.blurred_photo_probability}) {
    if (!(p >= 0.0 && p <= 1.0)) return fail("fault probabilities must be from 0 to 1");
  }
  if (ultrasonic.missed_echo_probability + ultrasonic.spurious_echo_probability > 1.0 ||
      camera.dropped_photo_probability + camera.black_photo_probability > 1.0) {
    return fail("the probabilities of one sensor's faults must add up to at most 1");
  }
  if (!(ultrasonic.spurious_min_m > 0.0 && ultrasonic.spurious_min_m <= ultrasonic.spurious_max_m &&
        std::isfinite(ultrasonic.spurious_max_m))) {
    return fail("spurious echoes need 0 < spurious_min_m <= spurious_max_m");
  }
  if (!(camera.blur_length_px >= 1.0 && camera.blur_length_px <= 100.0)) {
    return fail("the motion blur must be from 1 to 100 pixels long");
  }
  for (const Poster& poster : posters) {
    if (poster.beside.empty()) return fail("a poster must hang beside a named marker");
    if (!(poster.side_m >= 0.02 && poster.side_m <= 1.0)) {
      return fail("a poster's side must be from 0.02 to 1 m");
    }
    if (!(std::abs(poster.offset_m) <= 2.0)) return fail("a poster's offset must be within 2 m");
  }
  for (double f : {drive.left_speed_factor, drive.right_speed_factor}) {
    if (!(f >= 0.0 && f <= 1.5)) return fail("speed factors must be from 0 to 1.5");
  }
  for (double f : {drive.left_scrape_n, drive.right_scrape_n}) {
    // Up to about a wheel's own grip (a quarter of the robot's weight): the wheels' explicit
    // friction steps stay stable.
    if (!(f >= 0.0 && f <= 2.0)) return fail("a scrape must be from 0 to 2 N");
  }
  if (!(battery.sag_per_minute >= 0.0 && battery.sag_per_minute <= 1.0)) {
    return fail("the battery sag must be from 0 to 1 per minute");
  }
  if (!(servo.jitter_sd_rad >= 0.0 && servo.jitter_sd_rad <= std::numbers::pi / 4)) {
    return fail("the servo jitter must be from 0 to 45 degrees");
  }
  return true;
}

FaultOptions LoadFaultOptions(const io::YamlField& section) {
  section.ExpectOnlyKeys(
      {"ultrasonic", "camera", "lighting", "posters", "drive", "battery", "servo"});
  FaultOptions f;
  auto probability = [](const io::YamlField& map, const char* key) {
    return map.Has(key) ? map.Required(key).Number(0.0, 1.0) : 0.0;
  };
  if (auto us = section.Optional("ultrasonic")) {
    us->ExpectOnlyKeys(
        {"missed_echo_probability", "spurious_echo_probability", "spurious_range_m"});
    f.ultrasonic.missed_echo_probability = probability(*us, "missed_echo_probability");
    f.ultrasonic.spurious_echo_probability = probability(*us, "spurious_echo_probability");
    if (auto range = us->Optional("spurious_range_m")) {
      const std::vector<double> r = range->Numbers(2);
      if (!(r[0] > 0.0 && r[0] <= r[1])) range->Fail("expected [min, max] with 0 < min <= max");
      f.ultrasonic.spurious_min_m = r[0];
      f.ultrasonic.spurious_max_m = r[1];
    }
    if (f.ultrasonic.missed_echo_probability + f.ultrasonic.spurious_echo_probability > 1.0) {
      us->Fail("expected missed_echo_probability + spurious_echo_probability <= 1");
    }
  }
  if (auto camera = section.Optional("camera")) {
    camera->ExpectOnlyKeys({"dropped_photo_probability", "black_photo_probability",
                            "blurred_photo_probability", "blur_length_px"});
    f.camera.dropped_photo_probability = probability(*camera, "dropped_photo_probability");
    f.camera.black_photo_probability = probability(*camera, "black_photo_probability");
    f.camera.blurred_photo_probability = probability(*camera, "blurred_photo_probability");
    if (auto length = camera->Optional("blur_length_px")) {
      f.camera.blur_length_px = length->Number(1.0, 100.0);
    }
    if (f.camera.dropped_photo_probability + f.camera.black_photo_probability > 1.0) {
      camera->Fail("expected dropped_photo_probability + black_photo_probability <= 1");
    }
  }
  if (auto lighting = section.Optional("lighting")) {
    lighting->ExpectOnlyKeys({"glare_markers", "shadow_markers"});
    auto names = [](const io::YamlField& map, const char* key) {
      std::vector<std::string> out;
      if (auto list = map.Optional(key)) {
        for (const io::YamlField& name : list->Elements()) out.push_back(name.String());
      }
      return out;
    };
    f.lighting.glare_markers = names(*lighting, "glare_markers");
    f.lighting.shadow_markers = names(*lighting, "shadow_markers");
  }
  if (auto posters = section.Optional("posters")) {
    for (const io::YamlField& p : posters->Elements()) {
      p.ExpectOnlyKeys({"shape", "beside", "offset", "size"});
      Poster poster;
      const io::YamlField shape = p.Required("shape");
      const std::string name = shape.String();
      if (name == "play") {
        poster.shape = Poster::Shape::kPlay;
      } else if (name == "foreign") {
        poster.shape = Poster::Shape::kForeign;
      } else if (name == "lookalike") {
        poster.shape = Poster::Shape::kLookalike;
      } else {
        shape.Fail("expected play, foreign or lookalike, got '" + name + "'");
      }
      poster.beside = p.Required("beside").String();
      poster.offset_m = p.Required("offset").Number(-2.0, 2.0);
      if (auto size = p.Optional("size")) poster.side_m = size->Number(0.02, 1.0);
      f.posters.push_back(poster);
    }
  }
  if (auto drive = section.Optional("drive")) {
    drive->ExpectOnlyKeys(
        {"left_speed_factor", "right_speed_factor", "left_scrape_n", "right_scrape_n"});
    if (auto v = drive->Optional("left_speed_factor"))
      f.drive.left_speed_factor = v->Number(0, 1.5);
    if (auto v = drive->Optional("right_speed_factor")) {
      f.drive.right_speed_factor = v->Number(0, 1.5);
    }
    if (auto v = drive->Optional("left_scrape_n")) f.drive.left_scrape_n = v->Number(0, 2);
    if (auto v = drive->Optional("right_scrape_n")) f.drive.right_scrape_n = v->Number(0, 2);
  }
  if (auto battery = section.Optional("battery")) {
    battery->ExpectOnlyKeys({"sag_per_minute"});
    f.battery.sag_per_minute = battery->Required("sag_per_minute").Number(0.0, 1.0);
  }
  if (auto servo = section.Optional("servo")) {
    servo->ExpectOnlyKeys({"jitter_sd_deg"});
    f.servo.jitter_sd_rad =
        servo->Required("jitter_sd_deg").Number(0.0, 45.0) * std::numbers::pi / 180.0;
  }
  return f;
}

FaultInjector::FaultInjector(const FaultOptions& options, std::uint64_t seed)
    : options_(options),
      echo_rng_(RandomStream(seed, kEchoFaultStream)),
      photo_rng_(RandomStream(seed, kPhotoFaultStream)),
      servo_rng_(RandomStream(seed, kServoFaultStream)),
      blur_rng_(RandomStream(seed, kBlurFaultStream)) {}

std::optional<double> FaultInjector::Echo(std::optional<double> echo_m) {
  const UltrasonicFaults& us = options_.ultrasonic;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double which = uniform(echo_rng_);
  const double where = uniform(echo_rng_);
  if (which < us.missed_echo_probability) return std::nullopt;
  if (which < us.missed_echo_probability + us.spurious_echo_probability) {
    const double spurious = us.spurious_min_m + where * (us.spurious_max_m - us.spurious_min_m);
    // A made-up echo only shows when it comes before the real one.
    return echo_m ? std::min(*echo_m, spurious) : spurious;
  }
  return echo_m;
}

FaultInjector::PhotoFault FaultInjector::NextPhoto() {
  const CameraFaults& camera = options_.camera;
  const double which = std::uniform_real_distribution<double>(0.0, 1.0)(photo_rng_);
  if (which < camera.dropped_photo_probability) return PhotoFault::kDropped;
  if (which < camera.dropped_photo_probability + camera.black_photo_probability) {
    return PhotoFault::kBlack;
  }
  return PhotoFault::kNone;
}

std::optional<double> FaultInjector::NextBlur() {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double which = uniform(blur_rng_);
  const double direction = std::numbers::pi * uniform(blur_rng_);
  if (which < options_.camera.blurred_photo_probability) return direction;
  return std::nullopt;
}

double FaultInjector::ServoEnd(double target_rad) {
  return target_rad +
         options_.servo.jitter_sd_rad * std::normal_distribution<double>(0, 1)(servo_rng_);
}

}  // namespace otslam::sim
