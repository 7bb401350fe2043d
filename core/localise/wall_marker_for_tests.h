// Synthetic scenes for the localisation tests: a wall marker's pose from where it is and which
// way its face looks, as the worlds place them (docs/conventions.md: the marker's z axis points
// into the wall, its y axis down).
#pragma once

#include <Eigen/Geometry>
#include <cmath>

namespace otslam::localise {

// A marker on a wall of the map: its face looks along `normal_yaw` into the room (the marker's
// z axis points the other way, into the wall), its centre at (x, y, height).
inline Eigen::Isometry3d WallMarker(double x, double y, double height, double normal_yaw) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z_in = -Eigen::Vector3d(std::cos(normal_yaw), std::sin(normal_yaw), 0);
  const Eigen::Vector3d y_down(0, 0, -1);
  pose.linear().col(0) = y_down.cross(z_in);
  pose.linear().col(1) = y_down;
  pose.linear().col(2) = z_in;
  pose.translation() = Eigen::Vector3d(x, y, height);
  return pose;
}

}  // namespace otslam::localise
