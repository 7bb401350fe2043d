// The motion characterisation's rig in the simulator, as `otslam characterize --backend sim`
// and its tests build it: a FixedCamera above the open floor stands in for the user's USB
// camera, the floor is measured from the world's floor marker as on a real rig, and the
// simulator puts the robot back at its start before each run (a person does it on the real
// robot). Everything past the camera is core/motion/overhead_rig.h's generic code. Beside it the
// rig keeps the simulator's true motion of every run, so that the camera's tables can be held
// against the truth of the very same runs (which no real rig can).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <numbers>
#include <vector>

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

// The true motion of each run, in the order the rig made them (ground truth, for evaluation).
struct TrueRunLog {
  std::vector<motion::MotionMeasure> runs;  // finished runs
  std::vector<double> battery_levels;       // state of charge at each run's start
  // The run under way: its kind and start.
  motion::MotionKind kind = motion::MotionKind::kTurn;
  geometry::Pose2 start;
  bool running = false;
};

struct SimOverheadRig {
  std::unique_ptr<FixedCamera> camera;
  motion::FloorReference floor;
  motion::CharacterizationRig rig;  // robot and overhead camera point at the above
  std::shared_ptr<TrueRunLog> truth = std::make_shared<TrueRunLog>();  // filled by reposition
};

// Builds the camera and measures the floor (`detector` as the characterisation will use it).
// `robot` must outlive the rig.
hal::Result<SimOverheadRig> OpenSimOverheadRig(SimRobot& robot, const SimOverheadOptions& options,
                                               const markers::DetectorOptions& detector);

// The tables of the rig's runs on the simulator's ground truth, in the layout
// motion::RunCameraCharacterization returns, after it has run with `options` (the robot
// standing where the last run left it). Empty when the camera left runs out (the runs would not
// pair up with its rows).
std::array<std::vector<motion::MotionRow>, 3> TrueTablesOfTheRuns(
    const SimOverheadRig& rig, const SimRobot& robot,
    const motion::CharacterizationOptions& options, int runs_without_marker);

}  // namespace otslam::sim
