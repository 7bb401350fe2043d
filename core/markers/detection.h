// What the detector reports for one marker in one photo: the thesis's detection tuple (photo
// number, ID, index of this ID within the photo, 12 pixel coordinates, centroid, R|t) plus what
// the map needs to weigh a view: its reprojection error and its planar-pose ambiguity.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>

#include "core/markers/marker_model.h"

namespace otslam::markers {

struct MarkerDetection {
  int id = 0;              // 1..4, or kUnknownMarkerId (5) for a well-formed marker of no known ID
  int index_in_photo = 0;  // 0, 1, ... among the detections of this ID in the same photo
  std::array<Eigen::Vector2d, kPointsPerMarker> points;  // pixels (distorted), model label order
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();    // mean of the six points, pixels

  // Marker frame to camera frame: p_C = T_camera_marker * p_K (docs/conventions.md). Metres.
  Eigen::Isometry3d T_camera_marker = Eigen::Isometry3d::Identity();
  double rms_px = 0.0;  // reprojection RMS of the six points under T_camera_marker

  // Planar-pose ambiguity: rms_best / rms_second of the two local minima, in (0, 1]. Near 1 the
  // two solutions explain the image equally well (frontal, small or distant markers) and the
  // orientation cannot be trusted; the map can weigh or drop such views.
  double ambiguity = 0.0;
  std::optional<Eigen::Isometry3d> alternative;  // the second solution, kept when ambiguous
};

}  // namespace otslam::markers
