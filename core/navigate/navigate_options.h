// Every threshold, tolerance and motion table of navigation, with defaults from the thesis where
// it gives one (Table 3.3, Table 3.5, Algorithm 1's 10 cm, the -90 ... 90 degree sweep) and our
// own choices elsewhere. A mission config overrides any of them; scenarios/navigate-sim.yaml lists
// every key with its unit and source.
#pragma once

#include <string>

#include "core/io/yaml_fields.h"
#include "core/localise/localise.h"
#include "core/navigate/layout.h"
#include "core/navigate/occupancy_grid.h"
#include "core/navigate/route_follower.h"

namespace otslam::navigate {

struct NavigateOptions {
  localise::CameraMount camera_mount;
  LayoutOptions layout;
  GridOptions grid;
  FollowOptions follow;  // with the plan, the relocalisation, the look-around and the tables
  bool IsValid(std::string* error) const;
};

// Reads the keys present in `config` over the defaults (unknown keys are an error). Throws
// io::InputError naming the file, line and field, also when the result is not IsValid.
NavigateOptions LoadNavigateOptions(const io::YamlField& config);

}  // namespace otslam::navigate
