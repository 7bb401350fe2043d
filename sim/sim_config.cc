#include "sim/sim_config.h"

#include <charconv>
#include <numbers>

#include "core/io/input_error.h"
#include "core/io/yaml_fields.h"
#include "sim/world_loader.h"

namespace otslam::sim {

SimConfig LoadSimConfig(const std::filesystem::path& scenario) {
  const io::YamlField root = io::YamlField::LoadFile(scenario);
  const io::YamlField sim = root.Required("sim");
  sim.ExpectOnlyKeys({"world", "robot", "camera", "start", "battery", "seed"});
  SimConfig config;
  config.scenario = scenario;
  config.world = sim.Required("world").Path();
  config.robot = sim.Required("robot").Path();
  if (auto camera = sim.Optional("camera")) config.camera = camera->Path();
  const io::YamlField start = sim.Required("start");
  start.ExpectOnlyKeys({"x", "y", "yaw_deg"});
  config.start.x = start.Required("x").Number();
  config.start.y = start.Required("y").Number();
  config.start.yaw = start.Required("yaw_deg").Number(-360.0, 360.0) * std::numbers::pi / 180.0;
  if (auto battery = sim.Optional("battery")) config.battery = battery->String();
  if (auto seed = sim.Optional("seed")) {
    config.seed = static_cast<std::uint64_t>(seed->Integer(0, 2147483647));
  }
  if (auto faults = root.Optional("faults")) config.faults = LoadFaultOptions(*faults);
  return config;
}

std::unique_ptr<SimRobot> OpenSimRobot(const SimConfig& config) {
  World world = LoadWorld(config.world);
  RobotModel model = LoadRobotModel(config.robot);
  const io::YamlField sim = io::YamlField::LoadFile(config.scenario).Required("sim");
  SimOptions options;
  options.start = config.start;
  options.seed = config.seed;
  options.faults = config.faults;
  if (!config.camera.empty()) options.camera = camera::LoadCameraModel(config.camera);
  std::string error;
  if (!ParseBatteryLevel(config.battery, model.battery, &options.battery_level, &error)) {
    const auto field = sim.Optional("battery");
    (field ? *field : sim).Fail(error);
  }
  if (!world.IsInsideWalls({config.start.x, config.start.y})) {
    sim.Required("start").Fail("the start position lies outside the world's walls (" +
                               world.file.string() + ")");
  }
  if (!options.IsValid(&error)) sim.Fail(error);
  if (const std::string wrong = CheckFaultsAgainstWorld(options.faults, world); !wrong.empty()) {
    io::YamlField::LoadFile(config.scenario).Required("faults").Fail(wrong);
  }
  return std::make_unique<SimRobot>(std::move(world), std::move(model), std::move(options));
}

hal::Result<std::unique_ptr<hal::Robot>> OpenSimBackend(const hal::BackendOptions& options) {
  if (options.config.empty()) {
    return hal::Status(hal::StatusCode::kInvalidArgument,
                       "sim: needs a scenario file (its sim: section names the world and robot)");
  }
  SimConfig config = LoadSimConfig(options.config);
  if (auto it = options.settings.find("seed"); it != options.settings.end()) {
    const std::string& text = it->second;
    std::uint64_t seed = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), seed);
    if (ec != std::errc() || ptr != text.data() + text.size()) {
      return hal::Status(hal::StatusCode::kInvalidArgument,
                         "sim: seed must be a non-negative integer, got '" + text + "'");
    }
    config.seed = seed;
  }
  return std::unique_ptr<hal::Robot>(OpenSimRobot(config));
}

}  // namespace otslam::sim
