#include "tools/otslam/run_truth.h"

#include "core/util/log.h"

#ifdef OTSLAM_HAVE_SIM
#include "sim/sim_robot.h"
#endif

namespace otslam::cli {

std::optional<GroundTruth> GroundTruthOf([[maybe_unused]] hal::Robot& robot) {
#ifndef OTSLAM_HAVE_SIM
  return std::nullopt;
#else
  const auto* sim = dynamic_cast<const sim::SimRobot*>(&robot);
  if (sim == nullptr) return std::nullopt;
  const sim::GroundTruth& truth = sim->ground_truth();
  GroundTruth out;
  for (const sim::PlacedMarker& m : truth.world.markers)
    out.markers.push_back({m.id, m.T_world_marker});
  for (const sim::TrajectorySample& s : truth.trajectory) {
    out.trajectory.push_back({hal::ToSeconds(s.time), s.pose});
  }
  out.collisions = static_cast<int>(truth.collisions.size());
  // Where and when, for a person looking into a run that touched something.
  for (const sim::Collision& c : truth.collisions) {
    LOG_INFO("run: collision at " << hal::ToSeconds(c.time) << " s robot time: " << c.what
                                  << " at (" << c.point.x() << ", " << c.point.y() << ") m, "
                                  << c.speed_mps << " m/s");
  }
  return out;
#endif
}

}  // namespace otslam::cli
