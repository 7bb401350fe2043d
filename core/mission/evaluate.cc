#include "core/mission/evaluate.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace otslam::mission {
namespace {

Eigen::Vector2d Extent(const std::vector<Eigen::Vector2d>& points) {
  if (points.empty()) return Eigen::Vector2d::Zero();
  Eigen::Vector2d lo = points.front(), hi = points.front();
  for (const Eigen::Vector2d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return hi - lo;
}

std::vector<Eigen::Vector2d> WallPoints(const std::vector<MarkerPose>& markers,
                                        const Eigen::Isometry3d& T, int wall_id) {
  std::vector<Eigen::Vector2d> points;
  for (const MarkerPose& m : markers) {
    if (m.id == wall_id) points.push_back((T * m.pose).translation().head<2>());
  }
  return points;
}

}  // namespace

std::optional<size_t> IdentifyOrigin(const std::vector<MarkerPose>& truth, int id,
                                     const Eigen::Isometry3d& T_world_camera,
                                     const Eigen::Isometry3d& T_camera_origin, double gate_m) {
  const Eigen::Vector3d seen = (T_world_camera * T_camera_origin).translation();
  std::optional<size_t> best;
  double best_distance = gate_m;
  for (size_t i = 0; i < truth.size(); ++i) {
    if (truth[i].id != id) continue;
    const double distance = (truth[i].pose.translation() - seen).norm();
    if (distance < best_distance) {
      best_distance = distance;
      best = i;
    }
  }
  return best;
}

Eigen::Isometry3d WorldFromMap(const Eigen::Isometry3d& T_world_origin,
                               const Eigen::Isometry3d& T_map_origin) {
  return T_world_origin * T_map_origin.inverse();
}

geometry::Pose2 Interpolate(const std::vector<StampedPose>& samples, double t) {
  assert(!samples.empty());
  if (t <= samples.front().t) return samples.front().pose;
  if (t >= samples.back().t) return samples.back().pose;
  const auto after = std::lower_bound(samples.begin(), samples.end(), t,
                                      [](const StampedPose& s, double v) { return s.t < v; });
  const StampedPose& b = *after;
  const StampedPose& a = *(after - 1);
  const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
  return {a.pose.x + f * (b.pose.x - a.pose.x), a.pose.y + f * (b.pose.y - a.pose.y),
          geometry::WrapAngle(a.pose.yaw + f * geometry::WrapAngle(b.pose.yaw - a.pose.yaw))};
}

Evaluation Evaluate(const std::vector<MarkerPose>& map, const std::vector<StampedPose>& trajectory,
                    const Eigen::Isometry3d& T_world_map, const std::vector<MarkerPose>& truth,
                    const std::vector<StampedPose>& true_trajectory,
                    const EvaluateOptions& options) {
  Evaluation e;
  double sum_squares = 0.0;
  const Eigen::Vector2d origin = T_world_map.translation().head<2>();
  double turn_dot = 0.0, turn_cross = 0.0;
  std::vector<bool> true_matched(truth.size(), false);
  for (const MarkerPose& m : map) {
    const Eigen::Vector2d p = (T_world_map * m.pose).translation().head<2>();
    double nearest = std::numeric_limits<double>::infinity();
    size_t nearest_index = 0;
    for (size_t k = 0; k < truth.size(); ++k) {
      const double distance = (truth[k].pose.translation().head<2>() - p).norm();
      if (truth[k].id == m.id && distance < nearest) {
        nearest = distance;
        nearest_index = k;
      }
    }
    if (nearest > options.match_gate_m) {
      ++e.markers_spurious;
      continue;
    }
    const Eigen::Vector2d nearest_true = truth[nearest_index].pose.translation().head<2>();
    if (true_matched[nearest_index]) ++e.markers_duplicated;
    true_matched[nearest_index] = true;
    ++e.markers_matched;
    e.marker_errors.push_back({m.key, m.id, nearest_true, p - nearest_true});
    sum_squares += nearest * nearest;
    e.marker_error_max_m = std::max(e.marker_error_max_m, nearest);
    const Eigen::Vector2d a = p - origin, b = nearest_true - origin;
    turn_dot += a.dot(b);
    turn_cross += a.x() * b.y() - a.y() * b.x();
  }
  if (e.markers_matched > 0) e.marker_error_rms_m = std::sqrt(sum_squares / e.markers_matched);
  // The map's turn is the opposite of the one that takes it onto the truth.
  e.turn_about_origin_rad = -std::atan2(turn_cross, turn_dot);

  e.extent_m = Extent(WallPoints(map, T_world_map, options.wall_marker_id));
  e.extent_true_m =
      Extent(WallPoints(truth, Eigen::Isometry3d::Identity(), options.wall_marker_id));

  if (!trajectory.empty() && !true_trajectory.empty()) {
    const geometry::Pose2 world_from_map = geometry::Pose2::FromIsometry3(T_world_map);
    double ate_squares = 0.0;
    for (const StampedPose& s : trajectory) {
      const geometry::Pose2 estimate = world_from_map * s.pose;
      const geometry::Pose2 truth_pose = Interpolate(true_trajectory, s.t);
      ate_squares +=
          std::pow(estimate.x - truth_pose.x, 2) + std::pow(estimate.y - truth_pose.y, 2);
    }
    e.ate_m = std::sqrt(ate_squares / trajectory.size());
  }
  return e;
}

}  // namespace otslam::mission
