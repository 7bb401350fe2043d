#include "core/map/frames.h"

#include <cmath>
#include <string>

namespace otslam::map {

bool CameraMount::IsValid(std::string* error) const {
  if (!std::isfinite(height_m) || !std::isfinite(forward_m) || height_m <= 0.0) {
    if (error) *error = "camera mount: height must be positive and both values finite";
    return false;
  }
  return true;
}

Eigen::Matrix3d RotationPanFromCamera() {
  Eigen::Matrix3d r;
  // Columns: the camera's x, y, z axes written in the pan frame.
  r << 0, 0, 1,  //
      -1, 0, 0,  //
      0, -1, 0;
  return r;
}

Eigen::Isometry3d BaseFromCamera(const CameraMount& mount, double pan_rad) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(pan_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                  RotationPanFromCamera();
  pose.translation() = Eigen::Vector3d(mount.forward_m, 0.0, mount.height_m);
  return pose;
}

Eigen::Isometry3d MapFromCamera(const geometry::Pose2& robot, const CameraMount& mount,
                                double pan_rad) {
  return robot.ToIsometry3() * BaseFromCamera(mount, pan_rad);
}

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
  return MapFromCamera(robot, mount, pan_rad) * T_camera_marker;
}

geometry::Pose2 RobotFromMarker(const Eigen::Isometry3d& T_map_marker, const CameraMount& mount,
                                double pan_rad, const Eigen::Isometry3d& T_camera_marker) {
  const Eigen::Isometry3d T_map_base =
      T_map_marker * (BaseFromCamera(mount, pan_rad) * T_camera_marker).inverse();
  return geometry::Pose2::FromIsometry3(T_map_base);
}

double MarkerFacingYaw(const Eigen::Isometry3d& T_map_marker) {
  const Eigen::Vector3d facing = -T_map_marker.linear().col(2);
  return std::atan2(facing.y(), facing.x());
}

Eigen::Vector2d ToThesisXZ(const Eigen::Vector3d& p_map) { return {p_map.y(), -p_map.x()}; }

double ToThesisAngle(double yaw_map_rad) { return geometry::WrapAngle(-yaw_map_rad); }

}  // namespace otslam::map
