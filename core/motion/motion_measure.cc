#include "core/motion/motion_measure.h"

#include <cmath>
#include <numbers>

namespace otslam::motion {

double TurnDegrees(MotionKind kind, double yaw_change_rad) {
  double deg = geometry::WrapAngle(yaw_change_rad) * 180.0 / std::numbers::pi;
  if (kind != MotionKind::kStraight && deg < -90.0) deg += 360.0;
  return deg;
}

MotionMeasure MeasureFromPoses(MotionKind kind, const geometry::Pose2& before,
                               const geometry::Pose2& after, const Eigen::Vector2d& marker_in_b) {
  MotionMeasure m;
  m.deg = TurnDegrees(kind, after.yaw - before.yaw);
  if (kind == MotionKind::kStraight) {
    m.cm = 100.0 * std::hypot(after.x - before.x, after.y - before.y);
  } else {
    const Eigen::Vector2d moved = after * marker_in_b - before * marker_in_b;
    m.cm = 100.0 * moved.dot(Eigen::Vector2d(std::cos(before.yaw), std::sin(before.yaw)));
  }
  return m;
}

MotionRow Summarize(double t_s, const std::vector<MotionMeasure>& runs) {
  MotionRow row;
  row.t_s = t_s;
  const double n = static_cast<double>(runs.size());
  for (const MotionMeasure& m : runs) {
    row.deg_mean += m.deg / n;
    row.cm_mean += m.cm / n;
  }
  if (runs.size() > 1) {
    for (const MotionMeasure& m : runs) {
      row.deg_sd += (m.deg - row.deg_mean) * (m.deg - row.deg_mean) / (n - 1);
      row.cm_sd += (m.cm - row.cm_mean) * (m.cm - row.cm_mean) / (n - 1);
    }
  }
  row.deg_sd = std::sqrt(row.deg_sd);
  row.cm_sd = std::sqrt(row.cm_sd);
  return row;
}

}  // namespace otslam::motion
