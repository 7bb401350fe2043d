#include "core/explore/box_clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/navigate/layout.h"

namespace otslam::explore {

std::array<double, 2> BoxGapsBesidePath(const geometry::Pose2& robot,
                                        const std::vector<localise::KnownMarker>& known,
                                        const BoxClearanceOptions& options) {
  constexpr double kStepM = 0.01;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::array<double, 2> gaps = {kInf, kInf};
  const geometry::Pose2 robot_from_map = robot.Inverse();
  for (const localise::KnownMarker& k : known) {
    if (k.id == options.wall_marker_id) continue;
    const std::vector<Eigen::Vector2d> box =
        navigate::BoxBehindMarker(k.T_map_marker, options.box_side_m);
    // Along each side of the box, every centimetre, in the robot's frame (x ahead, y left).
    for (size_t i = 0; i < box.size(); ++i) {
      const Eigen::Vector2d& a = box[i];
      const Eigen::Vector2d& b = box[(i + 1) % box.size()];
      const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kStepM)));
      for (int s = 0; s <= steps; ++s) {
        const Eigen::Vector2d q = robot_from_map * (a + (b - a) * (static_cast<double>(s) / steps));
        if (q.x() < 0.0 || q.x() > options.reach_m) continue;
        const double gap = std::abs(q.y()) - options.half_width_m;
        if (gap <= 0.0) continue;
        double& side = gaps[q.y() > 0.0 ? 0 : 1];
        side = std::min(side, gap);
      }
    }
  }
  return gaps;
}

}  // namespace otslam::explore
