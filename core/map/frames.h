// The frame arithmetic shared by the map, localisation and the optimisers, written once so that
// every part composes robot, pan, camera and marker poses the same way (docs/conventions.md).
// A photo's camera sits on a planar robot pose: map <- base (Pose2) <- pan (mount offset,
// height, pan angle about z) <- camera (OpenCV axes) <- marker (the detection's R|t).
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "core/geometry/pose2.h"

namespace otslam::map {

// Where the camera's optical centre sits on the robot (the robot model gives these). The pan
// servo turns the camera about the vertical through this point.
struct CameraMount {
  double height_m = 0.10;   // optical centre above the floor
  double forward_m = 0.05;  // ahead of the base origin, along the robot's x
  bool IsValid(std::string* error) const;
};

// Pan frame P to camera frame C: z_C = x_P, x_C = -y_P, y_C = -z_P.
Eigen::Matrix3d RotationPanFromCamera();
// T_base_camera for a pan angle (radians, positive turns left).
Eigen::Isometry3d BaseFromCamera(const CameraMount& mount, double pan_rad);
// T_map_camera for a robot pose in the map frame.
Eigen::Isometry3d MapFromCamera(const geometry::Pose2& robot, const CameraMount& mount,
                                double pan_rad);

// The origin marker's pose in the map frame M: x_M = -z_K, y_M = x_K, z_M = -y_K, with the map
// origin on the floor `height_m` below the marker's centre.
Eigen::Isometry3d MapFromOriginMarker(double height_m);

// Eq. 3.16 in our frames: the global pose of a marker seen at `T_camera_marker` from a robot at
// `robot` with pan `pan_rad`.
Eigen::Isometry3d MapFromMarker(const geometry::Pose2& robot, const CameraMount& mount,
                                double pan_rad, const Eigen::Isometry3d& T_camera_marker);

// Eq. 3.4 and 3.6 in our frames: the robot pose that puts a marker known at `T_map_marker` where
// the camera sees it. The 3D solution is projected on the floor (docs/conventions.md).
geometry::Pose2 RobotFromMarker(const Eigen::Isometry3d& T_map_marker, const CameraMount& mount,
                                double pan_rad, const Eigen::Isometry3d& T_camera_marker);

// Heading of the marker's face (its -z axis, pointing out of its surface) in the floor plane of
// M, radians in (-pi, pi]. The origin marker faces along x_M: 0.
double MarkerFacingYaw(const Eigen::Isometry3d& T_map_marker);

// The thesis's x-z plane (the origin marker's frame): x_thesis = y_M, z_thesis = -x_M. Angles
// about the thesis's y (= -z_M) are the negated yaw. For tables printed in the thesis's form.
Eigen::Vector2d ToThesisXZ(const Eigen::Vector3d& p_map);
double ToThesisAngle(double yaw_map_rad);

}  // namespace otslam::map
