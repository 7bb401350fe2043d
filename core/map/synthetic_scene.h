// A synthetic mapping run with known answers: markers on the walls of a rectangular arena (and
// on two boxes), a robot driving one loop around it counter-clockwise and photographing at
// evenly spaced stops, each photo's pixels made by projecting MarkerFramePoints through the real
// camera model with Gaussian noise, and each detection's R|t solved from those pixels (PnP), as
// the detector does. The robot pose estimates drift as a random walk, reset when the origin is
// in view (as eq. 3.4 does), so re-seeing the origin exposes the accumulated error. Test and
// benchmark data only.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/geometry/pose2.h"
#include "core/map/map.h"

namespace otslam::map {

struct SceneOptions {
  Eigen::Vector2d arena_m{2.0, 1.2};  // inner size of the walls (thesis arena)
  double wall_marker_spacing_m = 0.6;
  bool boxes = true;              // two boxes of 0.16 m with one obstacle marker each
  double marker_height_m = 0.12;  // marker centres above the floor
  double path_offset_m = 0.3;     // the robot's loop runs this far inside the walls
  int photos = 44;                // stops along one loop; the last one is back at the start
  double loops = 1.0;             // how many times round
  double pixel_noise_px = 0.5;
  double drift_xy_m = 0.004;  // per photo, standard deviation of the estimate's random walk
  double drift_yaw_rad = 0.004;
  double pose_noise_xy_m = 0.0;  // independent per-photo error on top of the drift
  double pose_noise_yaw_rad = 0.0;
  bool reset_at_origin = true;  // localisation snaps to the origin when it is in view
  double max_distance_m = 1.8;  // beyond this a marker is not detected
  double min_distance_m = 0.25;
  unsigned seed = 1;
  camera::CameraModel camera = camera::ThesisCamera();
  MapOptions map;
};

struct TrueMarker {
  int id = 1;
  Eigen::Isometry3d T_map_marker = Eigen::Isometry3d::Identity();  // in M of the true origin
};

struct SyntheticScene {
  SceneOptions options;
  std::vector<TrueMarker> markers;          // [0] is the origin marker
  std::vector<geometry::Pose2> true_robot;  // per photo, in M
  std::vector<PhotoRecord> photos;          // estimated poses and detections, as a run sees them
  std::vector<std::vector<int>> truth;      // per photo, per detection: index into markers
  int observations() const;
};

SyntheticScene MakeScene(const SceneOptions& options);

// Feeds the scene's photos into a map as a run would: the first photo starts it at the origin
// (its first detection is the origin marker), the rest are added in order.
MarkerMap BuildMap(const SyntheticScene& scene);

// The true marker (index into scene.markers) a node's first observation came from.
int TrueMarkerOf(const SyntheticScene& scene, const MarkerNode& node);

}  // namespace otslam::map
