// `otslam run` for the navigation missions (core/navigate): `relocalise` puts the simulated robot
// down at random poses and checks where it finds itself; `navigate` finds itself, then drives a
// route (planned to a goal, or given by hand) with each advance mode asked for, from the same
// start, and reports steps, time, final error and collisions, with a picture of each run. The
// evaluation against ground truth happens here, outside the core's loops.
#pragma once

#include "core/mission/scenario.h"
#include "tools/otslam/scenario_run.h"

namespace otslam::cli {

int RunNavigationScenario(const RunRequest& request, const mission::Scenario& scenario,
                          const hal::BackendRegistry& backends);

}  // namespace otslam::cli
