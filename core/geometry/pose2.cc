#include "core/geometry/pose2.h"

namespace otslam::geometry {

double WrapAngle(double angle_rad) {
  double a = std::remainder(angle_rad, 2.0 * M_PI);
  if (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

Pose2 Pose2::operator*(const Pose2& other) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {x + c * other.x - s * other.y, y + s * other.x + c * other.y, WrapAngle(yaw + other.yaw)};
}

Pose2 Pose2::Inverse() const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {-c * x - s * y, s * x - c * y, WrapAngle(-yaw)};
}

Eigen::Vector2d Pose2::operator*(const Eigen::Vector2d& p) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()};
}

Eigen::Isometry3d Pose2::ToIsometry3() const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(x, y, 0.0);
  return pose;
}

Pose2 Pose2::FromIsometry3(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d x_axis = pose.linear().col(0);
  return {pose.translation().x(), pose.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
}

}  // namespace otslam::geometry
