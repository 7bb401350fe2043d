#include "hal/pi/pi_config.h"

#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>

#include "core/io/yaml_fields.h"

namespace otslam::pi {
namespace {

constexpr int kMaxLine = 255;
constexpr double kDegree = std::numbers::pi / 180.0;

// Rounded to the nanosecond (hal::Seconds truncates, which turns 1e-6 s into 999 ns).
hal::Duration RoundedSeconds(double s) {
  return std::chrono::round<hal::Duration>(std::chrono::duration<double>(s));
}
hal::Duration Micros(double us) { return RoundedSeconds(us * 1e-6); }

struct Problem {
  std::string field;  // "drive.motors[2].enable"
  std::string what;
};

std::optional<Problem> FindProblem(const PiConfig& c) {
  // Every line once, and a name for each so a clash names both users.
  std::map<int, std::string> users;
  std::optional<Problem> clash;
  auto use = [&](int line, const std::string& field) {
    if (clash) return;
    if (line < 0 || line > kMaxLine) {
      clash = Problem{field, "a line offset in 0.." + std::to_string(kMaxLine)};
      return;
    }
    auto [it, inserted] = users.emplace(line, field);
    if (!inserted) {
      clash = Problem{field, "line " + std::to_string(line) + " is already used by " + it->second};
    }
  };
  const DriveConfig& d = c.drive;
  use(d.latch_line, "drive.latch");
  use(d.clock_line, "drive.clock");
  use(d.data_line, "drive.data");
  for (size_t i = 0; i < d.motors.size(); ++i) {
    use(d.motors[i].enable_line, "drive.motors[" + std::to_string(i) + "].enable");
  }
  use(c.pan.line, "pan.line");
  use(c.tilt.line, "tilt.line");
  use(c.ultrasonic.trigger_line, "ultrasonic.trigger");
  use(c.ultrasonic.echo_line, "ultrasonic.echo");
  if (clash) return clash;

  if (d.motors.empty()) return Problem{"drive.motors", "at least one motor"};
  std::map<int, std::string> bits;
  bool left = false;
  bool right = false;
  for (size_t i = 0; i < d.motors.size(); ++i) {
    const MotorConfig& m = d.motors[i];
    const std::string field = "drive.motors[" + std::to_string(i) + "]";
    for (auto [bit, name] :
         {std::pair{m.forward_bit, ".forward_bit"}, {m.backward_bit, ".backward_bit"}}) {
      if (bit < 0 || bit > 7) return Problem{field + name, "a bit of the direction byte, 0..7"};
      auto [it, inserted] = bits.emplace(bit, field + name);
      if (!inserted) {
        return Problem{field + name, "bit " + std::to_string(bit) + " is already " + it->second};
      }
    }
    (m.side == Side::kLeft ? left : right) = true;
  }
  if (!left || !right) return Problem{"drive.motors", "motors on both sides (left and right)"};
  if (!(d.duty >= 0.0 && d.duty <= 1.0)) return Problem{"drive.duty", "a duty in 0..1"};
  if (!(d.pwm_hz > 0.0 && d.pwm_hz <= 10000.0)) return Problem{"drive.pwm_hz", "0 < Hz <= 10000"};
  if (d.max_primitive <= hal::Duration::zero()) {
    return Problem{"drive.max_primitive_s", "a positive duration"};
  }

  for (auto [servo, name] : {std::pair{&c.pan, "pan"}, {&c.tilt, "tilt"}}) {
    const std::string field = name;
    if (!(servo->min_pulse > hal::Duration::zero() && servo->min_pulse < servo->centre_pulse &&
          servo->centre_pulse < servo->max_pulse)) {
      return Problem{field + ".centre_us", "0 < min_us < centre_us < max_us"};
    }
    if (servo->max_pulse >= servo->period) {
      return Problem{field + ".max_us", "a pulse shorter than the period"};
    }
    if (servo->pulse_per_quarter_turn == hal::Duration::zero()) {
      return Problem{field + ".us_per_90deg", "a non-zero slope"};
    }
  }
  if (c.ultrasonic.readings < 1 || c.ultrasonic.readings % 2 == 0) {
    return Problem{"ultrasonic.readings", "an odd number of readings (their median is used)"};
  }
  return std::nullopt;
}

// The deepest field of `path` present in the file, for the line number of an error.
io::YamlField Nearest(const io::YamlField& root, const std::string& path) {
  io::YamlField field = root;
  std::stringstream parts(path);
  std::string part;
  while (std::getline(parts, part, '.')) {
    const auto bracket = part.find('[');
    const std::string key = part.substr(0, bracket);
    if (!field.Has(key)) break;
    field = field.Required(key);
    if (bracket != std::string::npos) {
      const size_t index = std::stoul(part.substr(bracket + 1));
      if (!field.IsSequence() || index >= field.Elements().size()) break;
      field = field.Elements()[index];
    }
  }
  return field;
}

// Up to an hour: every timing here is far shorter, and a bound keeps the conversion to whole
// nanoseconds in range (1e300 us would overflow it).
hal::Duration DurationOr(const io::YamlField& map, const std::string& key, double scale,
                         hal::Duration fallback) {
  constexpr double kMaxSeconds = 3600.0;
  if (!map.Has(key)) return fallback;
  return RoundedSeconds(map.Required(key).Number(0.0, kMaxSeconds / scale) * scale);
}

int LineOr(const io::YamlField& map, const std::string& key, int fallback) {
  return map.Has(key) ? map.Required(key).Integer(0, kMaxLine) : fallback;
}

void ParseDrive(const io::YamlField& f, DriveConfig& d) {
  f.ExpectOnlyKeys({"latch", "clock", "data", "shift_edge_us", "motors", "pwm_hz", "duty",
                    "max_primitive_s", "watchdog_grace_ms"});
  d.latch_line = LineOr(f, "latch", d.latch_line);
  d.clock_line = LineOr(f, "clock", d.clock_line);
  d.data_line = LineOr(f, "data", d.data_line);
  d.shift_edge = DurationOr(f, "shift_edge_us", 1e-6, d.shift_edge);
  if (auto motors = f.Optional("motors")) {
    if (!motors->IsSequence()) motors->Fail("expected a list of motors");
    d.motors.clear();
    for (const auto& m : motors->Elements()) {
      m.ExpectOnlyKeys({"name", "side", "enable", "forward_bit", "backward_bit"});
      d.motors.push_back(MotorConfig{
          .name = m.Required("name").String(),
          .side =
              m.Required("side").Choice({"left", "right"}) == "left" ? Side::kLeft : Side::kRight,
          .enable_line = m.Required("enable").Integer(0, kMaxLine),
          .forward_bit = m.Required("forward_bit").Integer(0, 7),
          .backward_bit = m.Required("backward_bit").Integer(0, 7),
      });
    }
  }
  if (f.Has("pwm_hz")) d.pwm_hz = f.Required("pwm_hz").Number(1.0, 10000.0);
  if (f.Has("duty")) d.duty = f.Required("duty").Number(0.0, 1.0);
  if (f.Has("max_primitive_s")) {
    d.max_primitive = RoundedSeconds(f.Required("max_primitive_s").Number(0.001, 3600.0));
  }
  d.watchdog_grace = DurationOr(f, "watchdog_grace_ms", 1e-3, d.watchdog_grace);
}

void ParseServo(const io::YamlField& f, ServoConfig& s) {
  f.ExpectOnlyKeys({"line", "centre_us", "us_per_90deg", "min_us", "max_us", "pulses", "period_ms",
                    "settle_ms", "sysfs_pwm_chip", "sysfs_pwm_channel", "initial_deg"});
  s.line = LineOr(f, "line", s.line);
  s.centre_pulse = DurationOr(f, "centre_us", 1e-6, s.centre_pulse);
  if (f.Has("us_per_90deg")) {
    s.pulse_per_quarter_turn = Micros(f.Required("us_per_90deg").Number(-5000.0, 5000.0));
  }
  s.min_pulse = DurationOr(f, "min_us", 1e-6, s.min_pulse);
  s.max_pulse = DurationOr(f, "max_us", 1e-6, s.max_pulse);
  if (f.Has("pulses")) s.pulses = f.Required("pulses").Integer(1, 100);
  s.period = DurationOr(f, "period_ms", 1e-3, s.period);
  s.settle = DurationOr(f, "settle_ms", 1e-3, s.settle);
  if (f.Has("sysfs_pwm_chip")) s.sysfs_pwm_chip = f.Required("sysfs_pwm_chip").String();
  if (f.Has("sysfs_pwm_channel"))
    s.sysfs_pwm_channel = f.Required("sysfs_pwm_channel").Integer(0, 63);
  if (f.Has("initial_deg"))
    s.initial_angle_rad = f.Required("initial_deg").Number(-90, 90) * kDegree;
}

void ParseUltrasonic(const io::YamlField& f, UltrasonicConfig& u) {
  f.ExpectOnlyKeys({"trigger", "echo", "trigger_us", "cm_per_echo_us", "readings",
                    "echo_start_timeout_ms", "max_range_m", "gap_ms"});
  u.trigger_line = LineOr(f, "trigger", u.trigger_line);
  u.echo_line = LineOr(f, "echo", u.echo_line);
  u.trigger_pulse = DurationOr(f, "trigger_us", 1e-6, u.trigger_pulse);
  if (f.Has("cm_per_echo_us")) u.cm_per_echo_us = f.Required("cm_per_echo_us").PositiveNumber();
  if (f.Has("readings")) u.readings = f.Required("readings").Integer(1, 15);
  u.echo_start_timeout = DurationOr(f, "echo_start_timeout_ms", 1e-3, u.echo_start_timeout);
  if (f.Has("max_range_m")) u.max_range_m = f.Required("max_range_m").Number(0.01, 20.0);
  u.gap = DurationOr(f, "gap_ms", 1e-3, u.gap);
}

void ParseCamera(const io::YamlField& f, CameraConfig& c) {
  f.ExpectOnlyKeys({"source", "device", "width", "height", "colour", "exposure_us", "analogue_gain",
                    "timeout_s", "flush_frames"});
  if (f.Has("source")) {
    const std::string source = f.Required("source").Choice({"libcamera", "video-capture", "none"});
    c.source = source == "libcamera"       ? CameraSource::kLibcamera
               : source == "video-capture" ? CameraSource::kVideoCapture
                                           : CameraSource::kNone;
  }
  if (f.Has("device")) c.device = f.Required("device").Integer(0, 63);
  if (f.Has("width")) c.width = f.Required("width").Integer(16, 8192);
  if (f.Has("height")) c.height = f.Required("height").Integer(16, 8192);
  c.colour = f.BoolOr("colour", c.colour);
  c.exposure = DurationOr(f, "exposure_us", 1e-6, c.exposure);
  if (f.Has("analogue_gain")) c.analogue_gain = f.Required("analogue_gain").Number(0.0, 64.0);
  if (f.Has("timeout_s")) c.timeout = RoundedSeconds(f.Required("timeout_s").Number(0.01, 60.0));
  if (f.Has("flush_frames")) c.flush_frames = f.Required("flush_frames").Integer(0, 30);
}

PiConfig Parse(const io::YamlField& root) {
  if (!root.IsMap()) root.Fail("expected a map of sections (gpio, drive, pan, ...)");
  root.ExpectOnlyKeys({"gpio", "drive", "pan", "tilt", "ultrasonic", "camera"});
  PiConfig c;
  if (auto gpio = root.Optional("gpio")) {
    gpio->ExpectOnlyKeys({"chip", "active_low"});
    c.chip = gpio->StringOr("chip", c.chip);
    if (auto lows = gpio->Optional("active_low")) {
      if (!lows->IsSequence()) lows->Fail("expected a list of line offsets");
      for (const auto& line : lows->Elements()) c.active_low.push_back(line.Integer(0, kMaxLine));
    }
  }
  if (auto f = root.Optional("drive")) ParseDrive(*f, c.drive);
  if (auto f = root.Optional("pan")) ParseServo(*f, c.pan);
  if (auto f = root.Optional("tilt")) ParseServo(*f, c.tilt);
  if (auto f = root.Optional("ultrasonic")) ParseUltrasonic(*f, c.ultrasonic);
  if (auto f = root.Optional("camera")) ParseCamera(*f, c.camera);
  if (auto problem = FindProblem(c)) {
    throw io::InputError(root.file(), Nearest(root, problem->field).line(), problem->field,
                         problem->what);
  }
  return c;
}

}  // namespace

bool PiConfig::IsValid(std::string* error) const {
  const auto problem = FindProblem(*this);
  if (problem && error != nullptr) *error = problem->field + ": " + problem->what;
  return !problem;
}

PiConfig LoadPiConfig(const std::filesystem::path& file) {
  return Parse(io::YamlField::LoadFile(file));
}

PiConfig ParsePiConfig(const std::string& yaml, const std::filesystem::path& origin) {
  return Parse(io::YamlField::LoadString(yaml, origin));
}

}  // namespace otslam::pi
