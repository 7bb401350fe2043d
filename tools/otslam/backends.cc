// The one place that knows which backends exist; the core only sees hal::Robot.
#include "hal/pi/pi_robot.h"
#include "hal/remote/remote_robot.h"
#include "tools/otslam/commands.h"
// Simulator.
#ifdef OTSLAM_HAVE_SIM
#include "sim/sim_config.h"
#endif

namespace otslam::cli {

void RegisterBackends([[maybe_unused]] hal::BackendRegistry& registry) {
  // Simulator.
#ifdef OTSLAM_HAVE_SIM
  registry.Register("sim", "simulated K0073 (Box2D, OSMesa); config: a scenario file",
                    sim::OpenSimBackend);
#endif

  // Raspberry Pi.
  registry.Register("pi",
                    "the real K0073 on this Raspberry Pi (libgpiod, libcamera); --config: pin file",
                    pi::OpenPiRobot);

  // Remote robot.
  registry.Register("remote",
                    "a robot served by `otslam robotd` elsewhere; settings: host, control_port, "
                    "vision_port, reply_timeout_s",
                    remote::OpenRemoteRobot);
}

}  // namespace otslam::cli
