// The one place that knows which backends exist; the core only sees hal::Robot.
#include "tools/otslam/commands.h"

namespace otslam::cli {

void RegisterBackends(hal::BackendRegistry& registry) {
  // Simulator.

  // Raspberry Pi.

  // Remote robot.

  (void)registry;
}

}  // namespace otslam::cli
