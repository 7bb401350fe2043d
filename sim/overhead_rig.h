// The motion characterisation's rig in the simulator, as `otslam characterize --backend sim`
// and its tests build it: a FixedCamera above the open floor stands in for the user's USB
// camera, the floor is measured from the world's floor marker as on a real rig, and the
// simulator puts the robot back at its start before each run (a person does it on the real
// robot). Everything past the camera is core/motion/overhead_rig.h's generic code.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <numbers>

#include "core/camera/camera_model.h"
#include "core/markers/detector.h"
#include "core/motion/overhead_rig.h"
#include "sim/fixed_camera.h"
#include "sim/sim_robot.h"

namespace otslam::sim {

struct SimOverheadOptions {
  // The thesis camera 1.1 m above the floor's centre, image right along the robot's start
  // heading (world x).
  Eigen::Isometry3d T_world_camera = LookingDown({0.0, 0.0}, 1.1, std::numbers::pi / 2);
  camera::CameraModel model = camera::ThesisCamera();
  double photo_time_s = 0.1;
  // Straight runs start this far along x (before the centre) so that they stay in view.
  double straight_start_m = -0.25;
  motion::FloorMarkerOptions floor;  // worlds/open-floor.yaml's: marker 2, 10 cm
};

struct SimOverheadRig {
  std::unique_ptr<FixedCamera> camera;
  motion::FloorReference floor;
  motion::CharacterizationRig rig;  // robot and overhead camera point at the above
};

// Builds the camera and measures the floor (`detector` as the characterisation will use it).
// `robot` must outlive the rig.
hal::Result<SimOverheadRig> OpenSimOverheadRig(SimRobot& robot, const SimOverheadOptions& options,
                                               const markers::DetectorOptions& detector);

}  // namespace otslam::sim
