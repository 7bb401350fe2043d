#include "core/map/frames.h"

#include <cmath>

namespace otslam::map {

Eigen::Isometry3d MapFromOriginMarker(double height_m) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  // Columns: the marker's x, y, z axes written in M.
  pose.linear() << 0, 0, -1,  //
      1, 0, 0,                //
      0, -1, 0;
  pose.translation() = Eigen::Vector3d(0.0, 0.0, height_m);
  return pose;
}

Eigen::Isometry3d MapFromMarker(const geometry::Pose2& robot, const CameraMount& mount,
                                double pan_rad, const Eigen::Isometry3d& T_camera_marker) {
  return localise::CameraPose(robot, mount, pan_rad) * T_camera_marker;
}

geometry::Pose2 RobotFromMarker(const Eigen::Isometry3d& T_map_marker, const CameraMount& mount,
                                double pan_rad, const Eigen::Isometry3d& T_camera_marker) {
  return localise::BasePose(T_map_marker * T_camera_marker.inverse(), mount, pan_rad);
}

double MarkerFacingYaw(const Eigen::Isometry3d& T_map_marker) {
  const Eigen::Vector3d facing = -T_map_marker.linear().col(2);
  return std::atan2(facing.y(), facing.x());
}

Eigen::Vector2d ToThesisXZ(const Eigen::Vector3d& p_map) { return {p_map.y(), -p_map.x()}; }

double ToThesisAngle(double yaw_map_rad) { return geometry::WrapAngle(-yaw_map_rad); }

}  // namespace otslam::map
