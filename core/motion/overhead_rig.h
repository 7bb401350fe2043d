// The thesis's motion characterisation (section 3.6) as the thesis ran it: marker 1 on the
// robot's back, a calibrated camera fixed above the floor, a photo before and after each timed
// primitive, and the motion read from the two detections of the back marker. The camera is any
// hal::Camera: the simulator's FixedCamera, or a USB webcam on a stand
// (pi::OpenVideoCaptureCamera). Nobody has to measure the camera's height or tilt: a second
// marker lying flat on the floor gives the floor's plane in the camera, and the motion is
// measured in that plane, as the robot moves on it.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/geometry/pose2.h"
#include "core/markers/detector.h"
#include "core/markers/marker_model.h"
#include "core/motion/motion_measure.h"
#include "core/motion/motion_tables.h"
#include "hal/robot.h"

namespace otslam::motion {

// The camera above the floor and its calibration (an `otslam calibrate` file).
struct OverheadCamera {
  hal::Camera* camera = nullptr;
  camera::CameraModel model;
};

// One overhead photo: the best detection of marker `id` (camera-from-marker pose), or nothing
// when the photo does not show it.
hal::Result<std::optional<Eigen::Isometry3d>> PhotographMarker(
    const OverheadCamera& overhead, int id, const markers::DetectorOptions& detector);

// The marker that shows the camera where the floor is: printed like the others, lying flat on
// the floor in view, anywhere off the robot's path (or taken away once the floor is measured).
struct FloorMarkerOptions {
  int id = 2;
  double side_m = 0.10;  // the black square's side, as printed
  int photos = 5;        // detections averaged

  bool IsValid(std::string* error) const;
};

// The floor frame F in the camera: origin at the floor marker's centre, x along its printed top
// (its -y), z up out of the floor. Only the plane matters to the measurement; the height and
// tilt are for the person checking the rig.
struct FloorReference {
  Eigen::Isometry3d T_camera_floor = Eigen::Isometry3d::Identity();
  double camera_height_m = 0.0;  // the camera's centre above the floor plane
  double camera_tilt_rad = 0.0;  // its optical axis away from straight down
  int photos_seen = 0;           // of FloorMarkerOptions::photos
};

// Photographs the floor marker `floor.photos` times and averages its pose. kUnavailable, with
// what to do, when no photo shows it.
hal::Result<FloorReference> MeasureFloor(const OverheadCamera& overhead,
                                         const FloorMarkerOptions& floor,
                                         const markers::DetectorOptions& detector);

// The floor-like frame a flat marker stands for (z into the floor, -y its printed top): same
// origin, x along its top, y to its left, z up. The floor marker's is the floor frame F.
Eigen::Isometry3d FlatMarkerFrame(const Eigen::Isometry3d& T_camera_marker);

// A marker lying flat with its printed top forward (the back marker: z down into the robot, -y
// along the robot's heading) as a planar pose in the floor frame: its centre dropped onto the
// floor and the heading of its top.
geometry::Pose2 FloorPoseOfFlatMarker(const Eigen::Isometry3d& T_camera_floor,
                                      const Eigen::Isometry3d& T_camera_marker);

// The back marker's motion between two overhead detections, in the tables' units: heading
// change (left positive) and its displacement along its start heading, or for straight runs the
// distance it moved, all in the floor's plane.
MotionMeasure MeasureFromDetections(MotionKind kind, const Eigen::Isometry3d& T_camera_floor,
                                    const Eigen::Isometry3d& T_camera_before,
                                    const Eigen::Isometry3d& T_camera_after);

struct CharacterizationRig {
  hal::Robot* robot = nullptr;
  OverheadCamera overhead;
  Eigen::Isometry3d T_camera_floor = Eigen::Isometry3d::Identity();  // from MeasureFloor
  // Puts the robot back at its start before a run of `kind` (the simulator moves it; on the
  // real robot a person does when asked). An error ends the characterisation.
  std::function<hal::Status(MotionKind kind)> reposition;
};

struct CharacterizationOptions {
  int runs = 10;  // per duration, as in the thesis
  std::vector<double> durations_s = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  double settle_s = 0.5;  // after the primitive, before the second photo
  int marker_id = 1;      // the back marker
  markers::DetectorOptions detector = markers::DefaultDetectorOptions();
};

struct CharacterizationResult {
  std::array<std::vector<MotionRow>, 3> tables;  // indexed by MotionKind
  // A photo showed no back marker: the run is left out (before the motion: the robot does not
  // move).
  int runs_without_marker = 0;
};

// Runs every kind and duration; `progress` (may be empty) hears each finished row.
hal::Result<CharacterizationResult> RunCameraCharacterization(
    const CharacterizationRig& rig, const CharacterizationOptions& options,
    const std::function<void(MotionKind, const MotionRow&)>& progress = {});

}  // namespace otslam::motion
