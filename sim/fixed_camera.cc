#include "sim/fixed_camera.h"

#include <cmath>
#include <stdexcept>

namespace otslam::sim {

FixedCamera::FixedCamera(SimRobot& robot, const Eigen::Isometry3d& T_world_camera,
                         const camera::CameraModel& camera, double photo_time_s)
    : robot_(robot),
      T_world_camera_(T_world_camera),
      camera_(camera),
      photo_time_s_(photo_time_s) {}

hal::Result<hal::Photo> FixedCamera::Capture() {
  const hal::Duration half = hal::Seconds(photo_time_s_ / 2);
  if (hal::Status waited = robot_.clock().WaitFor(half); !waited.ok()) return waited;
  hal::Photo photo;
  try {
    photo.image = robot_.RenderView(T_world_camera_, camera_, true);
  } catch (const std::runtime_error& e) {
    return hal::Status(hal::StatusCode::kDeviceError, std::string("overhead camera: ") + e.what());
  }
  photo.stamp = robot_.clock().Now();
  photo.number = ++photos_taken_;
  if (hal::Status waited = robot_.clock().WaitFor(half); !waited.ok()) return waited;
  return photo;
}

Eigen::Isometry3d LookingDown(const Eigen::Vector2d& centre, double height_m, double up_yaw_rad) {
  // z_C straight down; -y_C (image up) along the floor direction up_yaw; x_C = y_C x z_C.
  const Eigen::Vector3d z(0, 0, -1);
  const Eigen::Vector3d y = -Eigen::Vector3d(std::cos(up_yaw_rad), std::sin(up_yaw_rad), 0);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = y.cross(z);
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = Eigen::Vector3d(centre.x(), centre.y(), height_m);
  return T;
}

}  // namespace otslam::sim
