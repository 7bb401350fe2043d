// What only a simulator can measure: the map and the trajectory against ground truth. Applied
// after the run, outside the core's loop. The map frame is taken to the world frame through
// the origin marker's true pose with no fitting (docs/conventions.md), so a wrong scale or a
// bent map shows in the figures instead of being fitted away. Errors are on the floor plane
// (x, y): the map is a floor map and its heights hang on the camera mount's nominal height.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "core/geometry/pose2.h"

namespace otslam::mission {

struct MarkerPose {
  int id = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  int key = -1;  // a map marker's node key (the pictures' labels); -1 for a true marker
};

// One map marker paired with its true marker, on the floor plane in world axes.
struct MarkerError {
  int key = -1;
  int id = 0;
  Eigen::Vector2d true_xy_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d error_xy_m = Eigen::Vector2d::Zero();  // estimate minus truth
};

struct StampedPose {
  double t = 0.0;  // seconds, robot clock
  geometry::Pose2 pose;
};

struct Evaluation {
  int markers_matched = 0;   // map markers paired with a true marker of the same ID
  int markers_spurious = 0;  // map markers with no true marker of their ID within the gate
  // Matched map markers whose true marker another, nearer-listed map marker matched already:
  // one marker mapped twice (re-seen beyond the association gate). Counted among the matched.
  int markers_duplicated = 0;
  double marker_error_rms_m = 0.0;
  double marker_error_max_m = 0.0;
  std::vector<MarkerError> marker_errors;  // the matched map markers, in the map's order
  Eigen::Vector2d extent_m = Eigen::Vector2d::Zero();  // world axes, from the wall markers
  Eigen::Vector2d extent_true_m = Eigen::Vector2d::Zero();
  double ate_m = 0.0;  // RMS of the robot position error over the estimated poses
  // The turn about the origin marker that best takes the matched markers onto their true
  // places (least squares), radians, counterclockwise seen from above: how far the map's frame
  // is turned from the origin marker's true facing. Rotation errors grow with distance from
  // the origin; this names that part of the marker errors.
  double turn_about_origin_rad = 0.0;
};

// The true marker that the run chose as its origin: the wall marker nearest to where the first
// photo saw it, placed with the camera's true pose. `T_world_camera` and `T_camera_origin` are
// that photo's true camera pose and detection. Nothing when no true marker of `id` is within
// `gate_m`.
std::optional<size_t> IdentifyOrigin(const std::vector<MarkerPose>& truth, int id,
                                     const Eigen::Isometry3d& T_world_camera,
                                     const Eigen::Isometry3d& T_camera_origin, double gate_m);

// T_world_map = T_world_origin (true) * T_map_origin^-1 (the run's anchor).
Eigen::Isometry3d WorldFromMap(const Eigen::Isometry3d& T_world_origin,
                               const Eigen::Isometry3d& T_map_origin);

struct EvaluateOptions {
  int wall_marker_id = 1;      // extents come from these
  double match_gate_m = 0.30;  // a map marker further than this from every true one is spurious
};

// `map` and `trajectory` in the map frame; `truth` and `true_trajectory` in the world frame
// (the latter sampled densely: it is interpolated at the estimates' times).
Evaluation Evaluate(const std::vector<MarkerPose>& map, const std::vector<StampedPose>& trajectory,
                    const Eigen::Isometry3d& T_world_map, const std::vector<MarkerPose>& truth,
                    const std::vector<StampedPose>& true_trajectory,
                    const EvaluateOptions& options = {});

// The pose at time t, linear between samples (heading by the shorter way); clamped at the ends.
// Precondition: `samples` non-empty and sorted by time.
geometry::Pose2 Interpolate(const std::vector<StampedPose>& samples, double t);

}  // namespace otslam::mission
