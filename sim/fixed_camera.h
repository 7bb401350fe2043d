// A calibrated camera fixed in the simulated world, behind hal::Camera: the overhead camera of
// the thesis's motion characterisation (section 3.6), which photographs the robot and its back
// marker from above. On the real robot the same role is played by a USB camera, so the
// characterisation code only ever sees a hal::Camera.
#pragma once

#include <Eigen/Geometry>

#include "core/camera/camera_model.h"
#include "hal/camera.h"
#include "sim/sim_robot.h"

namespace otslam::sim {

class FixedCamera : public hal::Camera {
 public:
  // `robot` must outlive the camera: photos cost its time and show its body.
  FixedCamera(SimRobot& robot, const Eigen::Isometry3d& T_world_camera,
              const camera::CameraModel& camera, double photo_time_s);

  hal::Result<hal::Photo> Capture() override;
  const camera::CameraModel& model() const { return camera_; }

 private:
  SimRobot& robot_;
  Eigen::Isometry3d T_world_camera_;
  camera::CameraModel camera_;
  double photo_time_s_;
  int photos_taken_ = 0;
};

// A camera `height_m` above the floor point `centre`, looking straight down, with the image's
// up direction (-y_C) along world `up_yaw_rad` on the floor.
Eigen::Isometry3d LookingDown(const Eigen::Vector2d& centre, double height_m, double up_yaw_rad);

}  // namespace otslam::sim
