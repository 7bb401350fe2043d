#include "sim/camera_mount.h"

namespace otslam::sim {

Eigen::Isometry3d CameraPoseInWorld(const geometry::Pose2& base, double pan_rad,
                                    const CameraMountModel& mount, double tilt_rad) {
  Eigen::Isometry3d T_base_pan = Eigen::Isometry3d::Identity();
  T_base_pan.translation() = Eigen::Vector3d(mount.forward_m, 0.0, mount.height_m);
  T_base_pan.linear() = Eigen::AngleAxisd(pan_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // z_C = x_P, x_C = -y_P, y_C = -z_P; tilting down turns z_C toward y_C.
  Eigen::Matrix3d R_pan_camera;
  R_pan_camera << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d T_pan_camera = Eigen::Isometry3d::Identity();
  T_pan_camera.linear() =
      R_pan_camera * Eigen::AngleAxisd(-tilt_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return base.ToIsometry3() * T_base_pan * T_pan_camera;
}

}  // namespace otslam::sim
