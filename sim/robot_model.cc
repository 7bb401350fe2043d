#include "sim/robot_model.h"

#include <cassert>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "core/io/atomic_file.h"
#include "core/io/yaml_fields.h"

namespace otslam::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr const char* kWheelNames[kNumWheels] = {"front_left", "rear_left", "front_right",
                                                 "rear_right"};

Eigen::Vector2d Point(const io::YamlField& field) {
  const auto v = field.Numbers(2);
  return {v[0], v[1]};
}

// Reads a section whose every key is listed in `keys` and required.
io::YamlField Section(const io::YamlField& root, const std::string& key,
                      const std::vector<std::string>& keys) {
  io::YamlField section = root.Required(key);
  section.ExpectOnlyKeys(keys);
  return section;
}

}  // namespace

CommandVariation& VariationModel::operator[](int kind) {
  assert(kind >= 0 && kind < 3);
  return kind == 0 ? turn : kind == 1 ? arc : straight;
}

const CommandVariation& VariationModel::operator[](int kind) const {
  return const_cast<VariationModel&>(*this)[kind];
}

double RobotModel::YawInertia() const {
  if (chassis.yaw_inertia_kgm2 > 0.0) return chassis.yaw_inertia_kgm2;
  const double l = chassis.length_m, w = chassis.width_m;
  return chassis.mass_kg * (l * l + w * w) / 12.0;
}

bool RobotModel::IsValid(std::string* error) const {
  auto fail = [error](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (!(chassis.length_m > 0 && chassis.width_m > 0 && chassis.height_m > 0 &&
        chassis.mass_kg > 0 && chassis.yaw_inertia_kgm2 >= 0)) {
    return fail("chassis sizes and mass must be positive");
  }
  for (int i = 0; i < kNumWheels; ++i) {
    const Eigen::Vector2d& p = wheels[i];
    if (std::abs(p.x()) > chassis.length_m / 2 || std::abs(p.y()) > chassis.width_m / 2) {
      return fail(std::string("wheel ") + kWheelNames[i] + " lies outside the chassis footprint");
    }
    const bool left = i == kFrontLeft || i == kRearLeft;
    const bool front = i == kFrontLeft || i == kFrontRight;
    if ((p.y() > 0) != left || (p.x() > 0) != front) {
      return fail(std::string("wheel ") + kWheelNames[i] +
                  " is not where its name says (x > 0 front, y > 0 left)");
    }
  }
  if (!(motor.no_load_speed_mps > 0 && motor.stall_force_n > 0 && motor.reflected_mass_kg > 0 &&
        motor.gear_friction_n >= 0 && motor.gear_friction_n < motor.stall_force_n &&
        motor.release_brake >= 0 && motor.release_brake <= 1 && motor.driver_drop_v >= 0 &&
        motor.stall_current_a >= 0)) {
    return fail(
        "motor: speed, force and mass must be positive, gear friction below the stall force, "
        "release brake in [0, 1], drop and current >= 0");
  }
  if (!(friction.longitudinal > 0 && friction.lateral > 0 && friction.slip_smoothing_mps > 0)) {
    return fail("friction coefficients and the slip smoothing must be positive");
  }
  for (int k = 0; k < 3; ++k) {
    const CommandVariation& v = variation[k];
    if (!(v.duration_sd_s >= 0 && v.duration_sd_s <= 0.2 && v.common_speed_sd >= 0 &&
          v.common_speed_sd < 0.5 && v.side_speed_sd >= 0 && v.side_speed_sd < 0.5)) {
      return fail(
          "variation: sds must be >= 0, the duration's at most 0.2 s, the speeds' below 0.5");
    }
  }
  const BatteryModel& b = battery;
  if (!(b.empty_v > motor.driver_drop_v && b.full_v > b.empty_v)) {
    return fail("battery: need driver drop < empty_v < full_v");
  }
  if (!(b.low_level >= 0 && b.low_level < b.nominal_level && b.nominal_level <= 1)) {
    return fail("battery: need 0 <= low_level < nominal_level <= 1");
  }
  if (!(b.capacity_ah > 0 && b.idle_current_a >= 0)) {
    return fail("battery: capacity must be positive and the idle current >= 0");
  }
  if (!(drive.primitive_duty > 0 && drive.primitive_duty <= 1 && drive.max_duration_s > 0)) {
    return fail("drive: duty must be in (0, 1] and the maximum duration positive");
  }
  const CameraMountModel& c = camera;
  if (!(c.height_m > 0 && c.pan_min_rad <= 0 && c.pan_max_rad >= 0 &&
        c.pan_min_rad >= -std::numbers::pi && c.pan_max_rad <= std::numbers::pi &&
        c.pan_speed_radps > 0 && c.pan_settle_s >= 0 && c.photo_time_s >= 0)) {
    return fail("camera: height and pan speed must be positive, the pan range must hold 0");
  }
  const UltrasonicModel& u = ultrasonic;
  if (!(u.cone_rad >= 0 && u.cone_rad < std::numbers::pi && u.rays >= 1 && u.min_range_m >= 0 &&
        u.max_range_m > u.min_range_m && u.noise_sd_m >= 0 && u.missed_echo_probability >= 0 &&
        u.missed_echo_probability <= 1 && u.measure_time_s >= 0)) {
    return fail("ultrasonic: need 0 <= cone < 180 deg, rays >= 1, min < max range, p in [0, 1]");
  }
  if (!(back_marker.id >= 1 && back_marker.id <= 4 && back_marker.side_m > 0 &&
        back_marker.quiet_zone_m >= 0)) {
    return fail("back_marker: id 1..4 and a positive side");
  }
  if (!(physics_step_s > 0 && physics_step_s <= 0.001)) {
    return fail("physics step must be in (0, 1 ms]");
  }
  return true;
}

RobotModel ParseRobotModel(const std::string& text, const std::filesystem::path& origin) {
  const io::YamlField root = io::YamlField::LoadString(text, origin);
  root.ExpectOnlyKeys({"name", "chassis", "wheels", "motor", "friction", "variation", "battery",
                       "drive", "camera", "ultrasonic", "back_marker", "physics_step_s"});
  RobotModel m;
  m.file = origin;
  m.name = root.Required("name").String();

  const auto chassis =
      Section(root, "chassis", {"length_m", "width_m", "height_m", "mass_kg", "yaw_inertia_kgm2"});
  m.chassis.length_m = chassis.Required("length_m").PositiveNumber();
  m.chassis.width_m = chassis.Required("width_m").PositiveNumber();
  m.chassis.height_m = chassis.Required("height_m").PositiveNumber();
  m.chassis.mass_kg = chassis.Required("mass_kg").PositiveNumber();
  m.chassis.yaw_inertia_kgm2 = chassis.NonNegativeNumberOr("yaw_inertia_kgm2", 0.0);

  const auto wheels = Section(root, "wheels", {kWheelNames, kWheelNames + kNumWheels});
  for (int i = 0; i < kNumWheels; ++i) m.wheels[i] = Point(wheels.Required(kWheelNames[i]));

  const auto motor =
      Section(root, "motor",
              {"no_load_speed_mps", "stall_force_n", "reflected_mass_kg", "gear_friction_n",
               "release_brake", "driver_drop_v", "stall_current_a"});
  m.motor.no_load_speed_mps = motor.Required("no_load_speed_mps").PositiveNumber();
  m.motor.stall_force_n = motor.Required("stall_force_n").PositiveNumber();
  m.motor.reflected_mass_kg = motor.Required("reflected_mass_kg").PositiveNumber();
  m.motor.gear_friction_n = motor.Required("gear_friction_n").NonNegativeNumber();
  m.motor.release_brake = motor.Required("release_brake").Number(0.0, 1.0);
  m.motor.driver_drop_v = motor.Required("driver_drop_v").NonNegativeNumber();
  m.motor.stall_current_a = motor.Required("stall_current_a").NonNegativeNumber();

  const auto friction =
      Section(root, "friction", {"longitudinal", "lateral", "slip_smoothing_mps"});
  m.friction.longitudinal = friction.Required("longitudinal").Number(0.01, 3.0);
  m.friction.lateral = friction.Required("lateral").Number(0.01, 3.0);
  m.friction.slip_smoothing_mps = friction.Required("slip_smoothing_mps").Number(1e-4, 0.5);

  const auto variation = Section(root, "variation", {"turn", "arc", "straight"});
  for (int k = 0; k < 3; ++k) {
    const auto kind = Section(variation, kVariationKinds[k],
                              {"duration_sd_s", "common_speed_sd", "side_speed_sd"});
    m.variation[k].duration_sd_s = kind.Required("duration_sd_s").Number(0.0, 0.2);
    m.variation[k].common_speed_sd = kind.Required("common_speed_sd").Number(0.0, 0.49);
    m.variation[k].side_speed_sd = kind.Required("side_speed_sd").Number(0.0, 0.49);
  }

  const auto battery =
      Section(root, "battery",
              {"full_v", "empty_v", "nominal_level", "low_level", "capacity_ah", "idle_current_a"});
  m.battery.full_v = battery.Required("full_v").PositiveNumber();
  m.battery.empty_v = battery.Required("empty_v").PositiveNumber();
  m.battery.nominal_level = battery.Required("nominal_level").Number(0.0, 1.0);
  m.battery.low_level = battery.Required("low_level").Number(0.0, 1.0);
  m.battery.capacity_ah = battery.Required("capacity_ah").PositiveNumber();
  m.battery.idle_current_a = battery.Required("idle_current_a").NonNegativeNumber();

  const auto drive = Section(root, "drive", {"primitive_duty", "max_duration_s"});
  m.drive.primitive_duty = drive.Required("primitive_duty").Number(0.01, 1.0);
  m.drive.max_duration_s = drive.Required("max_duration_s").PositiveNumber();

  const auto camera = Section(root, "camera",
                              {"height_m", "forward_m", "pan_min_deg", "pan_max_deg",
                               "pan_speed_deg_s", "pan_settle_s", "photo_time_s"});
  m.camera.height_m = camera.Required("height_m").PositiveNumber();
  m.camera.forward_m = camera.Required("forward_m").Number();
  m.camera.pan_min_rad = camera.Required("pan_min_deg").Number(-180.0, 0.0) * kDeg;
  m.camera.pan_max_rad = camera.Required("pan_max_deg").Number(0.0, 180.0) * kDeg;
  m.camera.pan_speed_radps = camera.Required("pan_speed_deg_s").PositiveNumber() * kDeg;
  m.camera.pan_settle_s = camera.Required("pan_settle_s").NonNegativeNumber();
  m.camera.photo_time_s = camera.Required("photo_time_s").NonNegativeNumber();

  const auto us =
      Section(root, "ultrasonic",
              {"position_m", "yaw_deg", "cone_deg", "rays", "min_range_m", "max_range_m",
               "noise_sd_m", "missed_echo_probability", "measure_time_s"});
  m.ultrasonic.position_m = Point(us.Required("position_m"));
  m.ultrasonic.yaw_rad = us.Required("yaw_deg").Number(-180.0, 180.0) * kDeg;
  m.ultrasonic.cone_rad = us.Required("cone_deg").Number(0.0, 179.0) * kDeg;
  m.ultrasonic.rays = us.Required("rays").Integer(1, 101);
  m.ultrasonic.min_range_m = us.Required("min_range_m").NonNegativeNumber();
  m.ultrasonic.max_range_m = us.Required("max_range_m").PositiveNumber();
  m.ultrasonic.noise_sd_m = us.Required("noise_sd_m").NonNegativeNumber();
  m.ultrasonic.missed_echo_probability = us.Required("missed_echo_probability").Number(0.0, 1.0);
  m.ultrasonic.measure_time_s = us.Required("measure_time_s").NonNegativeNumber();

  const auto marker = Section(root, "back_marker", {"id", "side_m", "quiet_zone_m", "position_m"});
  m.back_marker.id = marker.Required("id").Integer(1, 4);
  m.back_marker.side_m = marker.Required("side_m").PositiveNumber();
  m.back_marker.quiet_zone_m = marker.Required("quiet_zone_m").NonNegativeNumber();
  m.back_marker.position_m = Point(marker.Required("position_m"));

  m.physics_step_s = root.Required("physics_step_s").Number(1e-5, 0.001);

  std::string error;
  if (!m.IsValid(&error)) root.Fail("inconsistent robot model: " + error);
  return m;
}

RobotModel LoadRobotModel(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw io::InputError(file, 0, "", "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseRobotModel(text.str(), file);
}

std::string RobotModelToYaml(const RobotModel& m, const std::string& header) {
  std::ostringstream o;
  o << std::setprecision(6);
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) o << "# " << line << "\n";
  auto point = [&o](const Eigen::Vector2d& p) { o << "[" << p.x() << ", " << p.y() << "]"; };
  o << "name: " << m.name << "\n";
  o << "chassis:\n"
    << "  length_m: " << m.chassis.length_m << "\n"
    << "  width_m: " << m.chassis.width_m << "\n"
    << "  height_m: " << m.chassis.height_m << "\n"
    << "  mass_kg: " << m.chassis.mass_kg << "\n"
    << "  yaw_inertia_kgm2: " << m.chassis.yaw_inertia_kgm2 << "\n";
  o << "wheels:\n";
  for (int i = 0; i < kNumWheels; ++i) {
    o << "  " << kWheelNames[i] << ": ";
    point(m.wheels[i]);
    o << "\n";
  }
  o << "motor:\n"
    << "  no_load_speed_mps: " << m.motor.no_load_speed_mps << "\n"
    << "  stall_force_n: " << m.motor.stall_force_n << "\n"
    << "  reflected_mass_kg: " << m.motor.reflected_mass_kg << "\n"
    << "  gear_friction_n: " << m.motor.gear_friction_n << "\n"
    << "  release_brake: " << m.motor.release_brake << "\n"
    << "  driver_drop_v: " << m.motor.driver_drop_v << "\n"
    << "  stall_current_a: " << m.motor.stall_current_a << "\n";
  o << "friction:\n"
    << "  longitudinal: " << m.friction.longitudinal << "\n"
    << "  lateral: " << m.friction.lateral << "\n"
    << "  slip_smoothing_mps: " << m.friction.slip_smoothing_mps << "\n";
  o << "variation:\n";
  for (int k = 0; k < 3; ++k) {
    o << "  " << kVariationKinds[k] << ":\n"
      << "    duration_sd_s: " << m.variation[k].duration_sd_s << "\n"
      << "    common_speed_sd: " << m.variation[k].common_speed_sd << "\n"
      << "    side_speed_sd: " << m.variation[k].side_speed_sd << "\n";
  }
  o << "battery:\n"
    << "  full_v: " << m.battery.full_v << "\n"
    << "  empty_v: " << m.battery.empty_v << "\n"
    << "  nominal_level: " << m.battery.nominal_level << "\n"
    << "  low_level: " << m.battery.low_level << "\n"
    << "  capacity_ah: " << m.battery.capacity_ah << "\n"
    << "  idle_current_a: " << m.battery.idle_current_a << "\n";
  o << "drive:\n"
    << "  primitive_duty: " << m.drive.primitive_duty << "\n"
    << "  max_duration_s: " << m.drive.max_duration_s << "\n";
  o << "camera:\n"
    << "  height_m: " << m.camera.height_m << "\n"
    << "  forward_m: " << m.camera.forward_m << "\n"
    << "  pan_min_deg: " << m.camera.pan_min_rad / kDeg << "\n"
    << "  pan_max_deg: " << m.camera.pan_max_rad / kDeg << "\n"
    << "  pan_speed_deg_s: " << m.camera.pan_speed_radps / kDeg << "\n"
    << "  pan_settle_s: " << m.camera.pan_settle_s << "\n"
    << "  photo_time_s: " << m.camera.photo_time_s << "\n";
  o << "ultrasonic:\n"
    << "  position_m: ";
  point(m.ultrasonic.position_m);
  o << "\n"
    << "  yaw_deg: " << m.ultrasonic.yaw_rad / kDeg << "\n"
    << "  cone_deg: " << m.ultrasonic.cone_rad / kDeg << "\n"
    << "  rays: " << m.ultrasonic.rays << "\n"
    << "  min_range_m: " << m.ultrasonic.min_range_m << "\n"
    << "  max_range_m: " << m.ultrasonic.max_range_m << "\n"
    << "  noise_sd_m: " << m.ultrasonic.noise_sd_m << "\n"
    << "  missed_echo_probability: " << m.ultrasonic.missed_echo_probability << "\n"
    << "  measure_time_s: " << m.ultrasonic.measure_time_s << "\n";
  o << "back_marker:\n"
    << "  id: " << m.back_marker.id << "\n"
    << "  side_m: " << m.back_marker.side_m << "\n"
    << "  quiet_zone_m: " << m.back_marker.quiet_zone_m << "\n"
    << "  position_m: ";
  point(m.back_marker.position_m);
  o << "\n";
  o << "physics_step_s: " << m.physics_step_s << "\n";
  return o.str();
}

void SaveRobotModel(const std::filesystem::path& file, const RobotModel& model,
                    const std::string& header) {
  io::WriteFileAtomically(file, RobotModelToYaml(model, header));
}

}  // namespace otslam::sim
