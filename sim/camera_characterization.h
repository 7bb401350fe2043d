// The thesis's motion characterisation (section 3.6) as the thesis ran it: marker 1 on the
// robot's back, a calibrated camera above, a photo before and after each timed primitive, and
// the motion read from the two detections of the back marker. It sees the robot and the camera
// only through the HAL, so the same code runs on the simulator (sim::FixedCamera above a
// SimRobot) and on the real robot with a USB camera.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/markers/detector.h"
#include "hal/robot.h"
#include "sim/motion_experiment.h"
#include "sim/motion_tables.h"

namespace otslam::sim {

struct CharacterizationRig {
  hal::Robot* robot = nullptr;
  hal::Camera* overhead = nullptr;
  camera::CameraModel overhead_model;
  // Puts the robot back at its start before a run of `kind` (the simulator moves it; on the
  // real robot a person does when asked).
  std::function<hal::Status(MotionKind kind)> reposition;
};

struct CharacterizationOptions {
  int runs = 10;  // per duration, as in the thesis
  std::vector<double> durations_s = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  double settle_s = 0.5;  // after the primitive, before the second photo
  int marker_id = 1;
  markers::DetectorOptions detector = markers::DefaultDetectorOptions();
};

struct CharacterizationResult {
  std::array<std::vector<MotionRow>, 3> tables;  // indexed by MotionKind
  int runs_without_marker = 0;  // a photo showed no back marker: the run is left out
};

// The back marker's motion between two overhead detections (camera-from-marker poses), in the
// tables' units: heading change (left positive; the marker's z points down into the robot) and
// the marker's displacement along the robot's initial heading (the marker's -y), or for
// straight runs the distance it moved on the floor.
MotionMeasure MeasureFromDetections(MotionKind kind, const Eigen::Isometry3d& T_camera_before,
                                    const Eigen::Isometry3d& T_camera_after);

// Runs every kind and duration; `progress` (may be empty) hears each finished row.
hal::Result<CharacterizationResult> RunCameraCharacterization(
    const CharacterizationRig& rig, const CharacterizationOptions& options,
    const std::function<void(MotionKind, const MotionRow&)>& progress = {});

}  // namespace otslam::sim
