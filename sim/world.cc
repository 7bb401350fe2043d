#include "sim/world.h"

#include <algorithm>
#include <cmath>

namespace otslam::sim {

std::array<Eigen::Vector2d, 4> Box::Footprint() const {
  const double hx = size_m.x() / 2, hy = size_m.y() / 2;
  const std::array<Eigen::Vector2d, 4> local = {Eigen::Vector2d(-hx, -hy), Eigen::Vector2d(hx, -hy),
                                                Eigen::Vector2d(hx, hy), Eigen::Vector2d(-hx, hy)};
  std::array<Eigen::Vector2d, 4> out;
  for (int i = 0; i < 4; ++i) out[i] = pose * local[i];
  return out;
}

double BrightnessGradient::GainAt(const Eigen::Vector2d& floor_point) const {
  const Eigen::Vector2d span = to - from;
  const double length2 = span.squaredNorm();
  if (length2 <= 0.0) return gain_from;
  const double s = std::clamp((floor_point - from).dot(span) / length2, 0.0, 1.0);
  return gain_from + s * (gain_to - gain_from);
}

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
