#include "core/navigate/test_arena.h"

#include <cmath>

namespace otslam::navigate::testing {

MapMarkerPose Marker(int key, int id, double x, double y, double facing_yaw) {
  const Eigen::Vector3d z(-std::cos(facing_yaw), -std::sin(facing_yaw), 0.0);  // into the wall
  const Eigen::Vector3d down(0, 0, -1);                                        // y, as printed
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = down.cross(z);
  T.linear().col(1) = down;
  T.linear().col(2) = z;
  T.translation() = Eigen::Vector3d(x, y, 0.13);
  return {key, id, T};
}

std::vector<MapMarkerPose> ThesisArena() {
  const double kPi = M_PI;
  return {Marker(0, 1, 0.3, 0.0, kPi / 2),  Marker(1, 1, 1.0, 0.0, kPi / 2),
          Marker(2, 1, 1.7, 0.0, kPi / 2),  Marker(3, 1, 2.0, 0.3, kPi),
          Marker(4, 1, 2.0, 0.9, kPi),      Marker(5, 1, 1.7, 1.2, -kPi / 2),
          Marker(6, 1, 1.0, 1.2, -kPi / 2), Marker(7, 1, 0.3, 1.2, -kPi / 2),
          Marker(8, 1, 0.0, 0.9, 0.0),      Marker(9, 1, 0.0, 0.3, 0.0),
          Marker(10, 2, 1.2, 0.6, kPi),     Marker(11, 3, 0.8, 0.6, 0.0),
          Marker(12, 4, 0.7, 0.5, -kPi / 2)};
}

}  // namespace otslam::navigate::testing
