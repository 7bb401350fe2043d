// A robot's pose on the floor: position (metres) and heading (radians, counter-clockwise from
// the frame's x axis). See docs/conventions.md for the frames.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace otslam::geometry {

// Wraps an angle to (-pi, pi].
double WrapAngle(double angle_rad);

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  // this * other: `other` expressed in this pose's frame, taken to the outer frame.
  Pose2 operator*(const Pose2& other) const;
  Pose2 Inverse() const;
  Eigen::Vector2d operator*(const Eigen::Vector2d& p) const;
  // The same pose in 3D, on the z = 0 plane, rotating about z.
  Eigen::Isometry3d ToIsometry3() const;
  // Projects a 3D pose onto the floor plane (keeps x, y and the heading of the x axis).
  static Pose2 FromIsometry3(const Eigen::Isometry3d& pose);
};

}  // namespace otslam::geometry
