#include "sim/overhead_rig.h"

namespace otslam::sim {

hal::Result<SimOverheadRig> OpenSimOverheadRig(SimRobot& robot, const SimOverheadOptions& options,
                                               const markers::DetectorOptions& detector) {
  SimOverheadRig out;
  out.camera = std::make_unique<FixedCamera>(robot, options.T_world_camera, options.model,
                                             options.photo_time_s);
  out.rig.robot = &robot;
  out.rig.overhead = {out.camera.get(), options.model};
  auto floor = motion::MeasureFloor(out.rig.overhead, options.floor, detector);
  if (!floor.ok()) return floor.status();
  out.floor = *floor;
  out.rig.T_camera_floor = floor->T_camera_floor;
  const double straight_start_m = options.straight_start_m;
  out.rig.reposition = [&robot, straight_start_m](motion::MotionKind kind) {
    robot.PlaceRobot({kind == motion::MotionKind::kStraight ? straight_start_m : 0.0, 0.0, 0.0});
    return hal::Status::Ok();
  };
  return out;
}

}  // namespace otslam::sim
