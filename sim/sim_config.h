// The simulator's part of a scenario file: its `sim:` section names the world, the robot model,
// the start pose, the battery level and the seed (scenarios/README.md shows a whole file; the
// rest of the file belongs to the mission). The `sim` backend is opened from such a file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "core/geometry/pose2.h"
#include "hal/registry.h"
#include "sim/faults.h"
#include "sim/sim_robot.h"

namespace otslam::sim {

struct SimConfig {
  std::filesystem::path scenario;  // the file it came from
  std::filesystem::path world;     // resolved against the scenario's folder
  std::filesystem::path robot;
  std::filesystem::path camera;     // OpenCV calibration YAML; empty: the thesis's camera
  geometry::Pose2 start;            // the file says {x, y, yaw_deg}: metres, metres, degrees
  std::string battery = "nominal";  // full, nominal, low or a state of charge 0..1
  std::uint64_t seed = 1;
  FaultOptions faults;  // the scenario's `faults:` section (beside `sim:`); none by default
};

// Reads the `sim:` and `faults:` sections of a scenario file; throws io::InputError naming the
// file, the line and the field.
SimConfig LoadSimConfig(const std::filesystem::path& scenario);

// Loads the world, the robot model and the camera a config names and builds the robot. Throws
// io::InputError for bad files (the battery level is checked against the robot model here).
std::unique_ptr<SimRobot> OpenSimRobot(const SimConfig& config);

// The `sim` backend: options.config is the scenario file, options.settings["seed"] overrides
// its seed.
hal::Result<std::unique_ptr<hal::Robot>> OpenSimBackend(const hal::BackendOptions& options);

}  // namespace otslam::sim
