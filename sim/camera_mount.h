// The robot camera's pose in the world for a robot pose and pan angle (frames in
// docs/conventions.md: base B, pan P, OpenCV camera C), from the camera mount of the robot model
// (sim/robot_model.h, robots/k0073.yaml: 0.13 m above the floor, 0.06 m ahead of B). The optical
// centre is taken to lie on the pan axis.
#pragma once

#include <Eigen/Geometry>

#include "core/geometry/pose2.h"
#include "sim/robot_model.h"

namespace otslam::sim {

// T_world_camera: the OpenCV camera frame in the world, for the base at `base` (world floor
// frame), the pan angle (positive turns the camera left) and a tilt (positive looks down).
Eigen::Isometry3d CameraPoseInWorld(const geometry::Pose2& base, double pan_rad,
                                    const CameraMountModel& mount, double tilt_rad = 0.0);

}  // namespace otslam::sim
