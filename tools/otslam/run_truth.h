// Ground truth for `otslam run`, from the simulator only: the true markers, the robot's true
// trajectory and its collisions, in the plain types the evaluation takes (core/mission). The
// runner asks for it after the mission, outside the core's loop; other backends have none.
#pragma once

#include <optional>
#include <vector>

#include "core/mission/evaluate.h"
#include "hal/robot.h"

namespace otslam::cli {

struct GroundTruth {
  std::vector<mission::MarkerPose> markers;      // world frame
  std::vector<mission::StampedPose> trajectory;  // base frame in the world, robot clock
  int collisions = 0;
};

// Nothing when `robot` is not the simulator.
std::optional<GroundTruth> GroundTruthOf(hal::Robot& robot);

}  // namespace otslam::cli
