// A scenario file names one reproducible run: the simulated setup (its `sim:` section is read
// by the sim backend, not here), the mission with its config, and what the run must achieve.
// `otslam run` loads it, runs the mission, evaluates and exits 0 when the expectations hold.
// The schema is documented in scenarios/README.md.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/explore/explore_options.h"
#include "core/navigate/navigate_mission.h"

namespace otslam::mission {

struct Expectations {
  bool completed = true;     // the mission reached its end condition (not a budget or error)
  bool no_collision = true;  // the robot touched nothing (simulator ground truth)
  int min_markers = 0;       // at least this many markers in the final map
  // Joint optimisation against ground truth (metres; extent as a fraction of the true one).
  std::optional<double> max_marker_error_m;
  std::optional<double> max_marker_rms_m;
  std::optional<double> max_extent_error;
  // Navigation (navigate missions): the robot's true final position within this of the goal.
  std::optional<double> goal_within_m;
  // Relocalisation (relocalise missions): at least this many poses found within 5 cm and 5
  // degrees; a confident wrong answer always fails the run.
  std::optional<int> min_relocalised;
  // A run that must stop safely and say why (a fault scenario): it ends without completing and
  // its end reason contains this text. Implies completed: false.
  std::optional<std::string> stops_because;
};

struct Scenario {
  std::filesystem::path file;
  std::string name;
  std::string description;
  std::string mission = "explore";     // the mission's kind: explore, navigate, relocalise
  explore::ExploreOptions explore;     // from mission.config (a file) and mission.explore (inline)
  navigate::NavigateMission navigate;  // mission.navigate, for navigate and relocalise
  std::optional<std::filesystem::path> camera;  // mission.camera: the detector's camera model
  Expectations expect;
};

// Throws io::InputError naming the file, line and field.
Scenario LoadScenario(const std::filesystem::path& file);

}  // namespace otslam::mission
