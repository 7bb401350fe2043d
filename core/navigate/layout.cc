#include "core/navigate/layout.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>

#include "core/geometry/pose2.h"

namespace otslam::navigate {

void Layout::Bounds(Eigen::Vector2d* lo, Eigen::Vector2d* hi) const {
  *lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  *hi = -*lo;
  const auto grow = [&](const Eigen::Vector2d& p) {
    *lo = lo->cwiseMin(p);
    *hi = hi->cwiseMax(p);
  };
  for (const Segment& s : walls) {
    grow(s.a);
    grow(s.b);
  }
  for (const auto& box : boxes) {
    for (const Eigen::Vector2d& p : box) grow(p);
  }
}

bool LayoutOptions::IsValid(std::string* error) const {
  if (!(same_wall_angle_rad > 0.0 && same_wall_angle_rad < M_PI / 4) ||
      !(same_wall_offset_m > 0.0) || !(wall_reach_m > 0.0) || !(wall_overhang_m >= 0.0) ||
      !(box_side_m > 0.0)) {
    *error =
        "layout: same_wall_angle in (0, 45) degrees; same_wall_offset_m, wall_reach_m and "
        "box_side_m positive; wall_overhang_m not negative";
    return false;
  }
  return true;
}

std::vector<MapMarkerPose> MarkersOf(const map::MarkerMap& map) {
  std::vector<MapMarkerPose> out;
  for (const map::MarkerNode& n : map.Nodes()) out.push_back({n.key, n.id, n.T_map_marker});
  return out;
}

std::vector<Eigen::Vector2d> BoxBehindMarker(const Eigen::Isometry3d& T_map_marker, double side_m) {
  const double facing = map::MarkerFacingYaw(T_map_marker);
  const Eigen::Vector2d n(std::cos(facing), std::sin(facing));  // out of the face
  const Eigen::Vector2d along(-n.y(), n.x());
  const Eigen::Vector2d centre = T_map_marker.translation().head<2>() - n * (side_m / 2);
  const double h = side_m / 2;
  // Counter-clockwise: n and along form a right-handed pair.
  return {centre + h * (n - along), centre + h * (n + along), centre + h * (-n + along),
          centre + h * (-n - along)};
}

namespace {

// The markers of one wall and the line fitted through them.
struct WallLine {
  std::vector<Eigen::Vector2d> points;
  Eigen::Vector2d facing_sum = Eigen::Vector2d::Zero();
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d along = Eigen::Vector2d::UnitX();   // unit, along the wall
  Eigen::Vector2d normal = Eigen::Vector2d::UnitY();  // unit, into the room
  double s_min = 0.0, s_max = 0.0;                    // the markers' extent along it

  void Fit() {
    centre.setZero();
    for (const Eigen::Vector2d& p : points) centre += p / static_cast<double>(points.size());
    normal = facing_sum.normalized();
    along = Eigen::Vector2d(-normal.y(), normal.x());
    // With markers spread along the wall their positions give the direction better than their
    // faces' orientations do (a few degrees of orientation error at a metre's range).
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (const Eigen::Vector2d& p : points) scatter += (p - centre) * (p - centre).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
    if (points.size() >= 2 && eig.eigenvalues()(1) > 0.2 * 0.2) {
      Eigen::Vector2d d = eig.eigenvectors().col(1);
      if (d.dot(along) < 0) d = -d;
      along = d;
      normal = Eigen::Vector2d(along.y(), -along.x());  // along turned back a right angle
    }
    s_min = std::numeric_limits<double>::infinity();
    s_max = -s_min;
    for (const Eigen::Vector2d& p : points) {
      const double s = (p - centre).dot(along);
      s_min = std::min(s_min, s);
      s_max = std::max(s_max, s);
    }
  }
  Eigen::Vector2d At(double s) const { return centre + s * along; }
};

// Where `line` meets `other`, as a distance along `line`; nothing when they are near parallel.
std::optional<double> Crossing(const WallLine& line, const WallLine& other) {
  const double denom = line.along.dot(other.normal);
  if (std::abs(denom) < std::cos(M_PI / 4)) return std::nullopt;
  return (other.centre - line.centre).dot(other.normal) / denom;
}

}  // namespace

Layout LayoutFromMarkers(const std::vector<MapMarkerPose>& markers, const LayoutOptions& options) {
  Layout layout;
  std::vector<WallLine> lines;
  for (const MapMarkerPose& m : markers) {
    if (m.id != options.wall_marker_id) {
      layout.boxes.push_back(BoxBehindMarker(m.T_map_marker, options.box_side_m));
      continue;
    }
    const double yaw = map::MarkerFacingYaw(m.T_map_marker);
    const Eigen::Vector2d n(std::cos(yaw), std::sin(yaw));
    const Eigen::Vector2d p = m.T_map_marker.translation().head<2>();
    WallLine* joined = nullptr;
    for (WallLine& line : lines) {
      // Joined by the faces' mean direction: a line fitted through two noisy markers may tilt.
      const Eigen::Vector2d facing = line.facing_sum.normalized();
      const double angle = std::acos(std::clamp(n.dot(facing), -1.0, 1.0));
      if (angle < options.same_wall_angle_rad &&
          std::abs((p - line.centre).dot(facing)) < options.same_wall_offset_m) {
        joined = &line;
        break;
      }
    }
    if (joined == nullptr) joined = &lines.emplace_back();
    joined->points.push_back(p);
    joined->facing_sum += n;
    joined->Fit();
  }
  for (const WallLine& line : lines) {
    double lo = line.s_min - options.wall_overhang_m;
    double hi = line.s_max + options.wall_overhang_m;
    double best_lo = options.wall_reach_m, best_hi = options.wall_reach_m;
    for (const WallLine& other : lines) {
      if (&other == &line) continue;
      const std::optional<double> s = Crossing(line, other);
      if (!s) continue;
      if (*s >= line.s_max && *s - line.s_max < best_hi) {
        best_hi = *s - line.s_max;
        hi = *s;
      }
      if (*s <= line.s_min && line.s_min - *s < best_lo) {
        best_lo = line.s_min - *s;
        lo = *s;
      }
    }
    layout.walls.push_back({line.At(lo), line.At(hi)});
  }
  return layout;
}

}  // namespace otslam::navigate
