// What a `navigate` or `relocalise` scenario asks (scenarios/README.md): the navigation options
// file, the saved map to navigate in, the goal or the hand-made route, the advance modes to
// compare, and for relocalisation how many random poses to try. Positions are in the world
// frame of the simulated setup, as a person reads them off the world's picture; the runner takes
// them into the map frame through the map's alignment with the world (simulator only).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "core/io/yaml_fields.h"
#include "core/navigate/navigate_options.h"

namespace otslam::navigate {

struct NavigateMission {
  NavigateOptions options;
  // A saved map (map.json of an exploration run); empty: the simulated world's own markers.
  std::filesystem::path map;
  std::optional<Eigen::Vector2d> goal;  // planned on the map's grid
  std::vector<Eigen::Vector2d> route;   // by hand, followed as given (when no goal)
  std::vector<AdvanceMode> compare{AdvanceMode::kVariable};  // each from the same start
  int poses = 10;                                            // relocalise: random poses to try
  std::uint64_t poses_seed = 1;                              // relocalise: their generator's seed
};

// Reads `mission.navigate`. Throws io::InputError naming the file, line and field.
NavigateMission LoadNavigateMission(const io::YamlField& field, bool relocalise);

}  // namespace otslam::navigate
