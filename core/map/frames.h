// The frame arithmetic the map adds to core/localise's (docs/conventions.md): the global pose of
// a sighting (eq. 3.16) and the robot pose a sighting implies, for a level robot on its planar
// pose; the origin marker's pose in M; and the thesis's x-z plane for tables and pictures.
// The camera on the robot (mount, pan) is localise::BaseFromCamera's, so the map, localisation
// and the optimisers compose poses the same way.
#pragma once

#include <Eigen/Geometry>

#include "core/geometry/pose2.h"
#include "core/localise/localise.h"

namespace otslam::map {

using localise::CameraMount;

// The origin marker's pose in the map frame M: x_M = -z_K, y_M = x_K, z_M = -y_K, with the map
// origin on the floor `height_m` below the marker's centre (what localise::OriginAnchor gives
// for the first sighting).
Eigen::Isometry3d MapFromOriginMarker(double height_m);

// Eq. 3.16 in our frames: MG = C M, C the camera of a level robot at `robot` with pan `pan_rad`.
Eigen::Isometry3d MapFromMarker(const geometry::Pose2& robot, const CameraMount& mount,
                                double pan_rad, const Eigen::Isometry3d& T_camera_marker);

// Eq. 3.4 and 3.6 in our frames: the robot pose that puts a marker known at `T_map_marker` where
// the camera sees it, projected on the floor.
geometry::Pose2 RobotFromMarker(const Eigen::Isometry3d& T_map_marker, const CameraMount& mount,
                                double pan_rad, const Eigen::Isometry3d& T_camera_marker);

// Heading of the marker's face (its -z axis, pointing out of its surface) in the floor plane of
// M, radians in (-pi, pi]. The origin marker faces along x_M: 0.
double MarkerFacingYaw(const Eigen::Isometry3d& T_map_marker);

// The thesis's x-z plane (the origin marker's frame): x_thesis = y_M, z_thesis = -x_M. Angles
// about the thesis's y (= -z_M) are the negated yaw. For tables and pictures in its form.
Eigen::Vector2d ToThesisXZ(const Eigen::Vector3d& p_map);
double ToThesisAngle(double yaw_map_rad);

}  // namespace otslam::map
