#include "sim/world.h"

namespace otslam::sim {

bool World::IsInsideWalls(const Eigen::Vector2d& p) const {
  // Even-odd rule: count crossings of a ray toward +x.
  bool inside = false;
  const auto& poly = walls.polygon;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

}  // namespace otslam::sim
