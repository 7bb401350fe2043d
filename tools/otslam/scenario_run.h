// `otslam run`: one scenario from start to report. Opens the backend the scenario names, runs
// the mission with the map saved after every photo, optimises the map both ways (the thesis's
// method and the joint bundle adjustment), evaluates against ground truth when the backend has
// it, and writes the run's files. The evaluation happens here, after the mission, never inside
// the core's loop.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "hal/registry.h"

namespace otslam::cli {

struct RunRequest {
  std::filesystem::path scenario;
  std::filesystem::path out;  // empty: out/<scenario name>
  std::optional<long long> seed;
  std::string backend = "sim";
  // The remote backend's robotd: host and ports (0: the protocol's 2001 and 2002).
  std::string robot_host;
  int control_port = 0, vision_port = 0;
  double reply_timeout_s = 0.0;  // 0: the remote backend's default
  bool resume = false;           // go on from DIR/map.json
  bool progress = true;          // a progress bar when stderr is a terminal
};

// The backend's options from the request: the scenario as its file, the seed, robotd's address.
hal::BackendOptions BackendOptionsOf(const RunRequest& request);

// Returns the exit code: kExitOk when the expectations hold, kExitFailed when not. Bad input
// throws io::InputError (the CLI turns it into kExitBadInput).
int RunScenario(const RunRequest& request, const hal::BackendRegistry& backends);

}  // namespace otslam::cli
