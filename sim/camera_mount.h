// Where the robot's camera sits on the chassis, and the camera's pose in the world for a robot
// pose and pan angle (frames in docs/conventions.md: base B, pan P, OpenCV camera C). The robot
// model file will provide the mount; until then DefaultCameraMount() is the one place that says
// where the K0073's camera is.
#pragma once

#include <Eigen/Geometry>

#include "core/geometry/pose2.h"

namespace otslam::sim {

struct CameraMount {
  double height_m = 0.13;   // optical centre above the floor (worlds/README.md)
  double forward_m = 0.06;  // pan axis ahead of the base origin, along x_B
  double left_m = 0.0;      // pan axis to the left of the base origin, along y_B
  double tilt_rad = 0.0;    // positive looks down
};

// The K0073's pan-tilt head: an estimate (the thesis gives no figures), 0.13 m above the floor
// and 0.06 m ahead of the midpoint between the wheels, level. The optical centre is taken to lie
// on the pan axis.
CameraMount DefaultCameraMount();

// T_world_camera: the OpenCV camera frame in the world, for the base at `base` (world floor
// frame) and the pan angle (positive turns the camera left).
Eigen::Isometry3d CameraPoseInWorld(const geometry::Pose2& base, double pan_rad,
                                    const CameraMount& mount);

}  // namespace otslam::sim
