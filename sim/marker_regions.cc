#include "sim/marker_regions.h"

#include <algorithm>
#include <cmath>

namespace otslam::sim {
namespace {

// Nearer than this to the camera's plane a corner counts as crossing it (metres).
constexpr double kMinDepthM = 0.01;
// Points per side of a pinhole rectangle when bending it through the lens.
constexpr int kSamplesPerSide = 16;

// Merges rectangles whose gap is under `gap` until none is, then clips to `bounds`.
std::vector<cv::Rect> Merge(std::vector<cv::Rect> rects, int gap, const cv::Rect& bounds) {
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t i = 0; i < rects.size() && !merged; ++i) {
      const cv::Rect grown(rects[i].x - gap, rects[i].y - gap, rects[i].width + 2 * gap,
                           rects[i].height + 2 * gap);
      for (size_t j = i + 1; j < rects.size() && !merged; ++j) {
        if ((grown & rects[j]).empty()) continue;
        rects[i] |= rects[j];
        rects.erase(rects.begin() + static_cast<long>(j));
        merged = true;
      }
    }
  }
  std::vector<cv::Rect> clipped;
  for (const cv::Rect& r : rects) {
    if (!(r & bounds).empty()) clipped.push_back(r & bounds);
  }
  return clipped;
}

}  // namespace

std::vector<cv::Rect> MarkerRegions(const Eigen::Isometry3d& T_world_camera,
                                    const camera::CameraModel& camera,
                                    const camera::CameraModel& pinhole,
                                    std::span<const PlacedMarker> markers,
                                    const MarkerRegionOptions& options) {
  const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
  // The pinhole's extent in normalised coordinates (x / z, y / z): no ray outside it is drawn.
  const double x_lo = (-0.5 - pinhole.cx) / pinhole.fx;
  const double x_hi = (pinhole.width - 0.5 - pinhole.cx) / pinhole.fx;
  const double y_lo = (-0.5 - pinhole.cy) / pinhole.fy;
  const double y_hi = (pinhole.height - 0.5 - pinhole.cy) / pinhole.fy;
  std::vector<cv::Rect> rects;
  for (const PlacedMarker& marker : markers) {
    const Eigen::Isometry3d T_camera_marker = T_camera_world * marker.T_world_marker;
    // The printed face looks along the marker's -z.
    const Eigen::Vector3d normal = -T_camera_marker.linear().col(2);
    if (normal.dot(-T_camera_marker.translation()) <= 0.0) continue;
    const double half = marker.side_m / 2 + (options.quiet_zone ? marker.quiet_zone_m : 0.0);
    // The quad through a pinhole is the convex hull of its corners' projections, once the part
    // nearer than kMinDepthM is cut off: a rectangle of normalised coordinates bounds it.
    std::vector<Eigen::Vector3d> corners;
    for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      corners.push_back(T_camera_marker * Eigen::Vector3d(sx * half, sy * half, 0.0));
    }
    double nx_lo = INFINITY, nx_hi = -INFINITY, ny_lo = INFINITY, ny_hi = -INFINITY;
    auto bound = [&](const Eigen::Vector3d& p) {
      nx_lo = std::min(nx_lo, p.x() / p.z());
      nx_hi = std::max(nx_hi, p.x() / p.z());
      ny_lo = std::min(ny_lo, p.y() / p.z());
      ny_hi = std::max(ny_hi, p.y() / p.z());
    };
    for (size_t k = 0; k < corners.size(); ++k) {
      const Eigen::Vector3d& a = corners[k];
      const Eigen::Vector3d& b = corners[(k + 1) % corners.size()];
      if (a.z() >= kMinDepthM) bound(a);
      if ((a.z() < kMinDepthM) != (b.z() < kMinDepthM)) {
        bound(a + (kMinDepthM - a.z()) / (b.z() - a.z()) * (b - a));  // where the side crosses
      }
    }
    if (!std::isfinite(nx_lo)) continue;  // all of it behind
    nx_lo = std::max(nx_lo, x_lo);
    nx_hi = std::min(nx_hi, x_hi);
    ny_lo = std::max(ny_lo, y_lo);
    ny_hi = std::min(ny_hi, y_hi);
    if (nx_lo >= nx_hi || ny_lo >= ny_hi) continue;
    // That rectangle through the lens: the lens maps it to the region inside its bent outline.
    double u_lo = INFINITY, u_hi = -INFINITY, v_lo = INFINITY, v_hi = -INFINITY;
    for (int k = 0; k <= kSamplesPerSide; ++k) {
      const double t = static_cast<double>(k) / kSamplesPerSide;
      const double x = nx_lo + t * (nx_hi - nx_lo), y = ny_lo + t * (ny_hi - ny_lo);
      for (const Eigen::Vector2d& n : {Eigen::Vector2d(x, ny_lo), Eigen::Vector2d(x, ny_hi),
                                       Eigen::Vector2d(nx_lo, y), Eigen::Vector2d(nx_hi, y)}) {
        const Eigen::Vector2d uv = camera.Project(Eigen::Vector3d(n.x(), n.y(), 1.0));
        u_lo = std::min(u_lo, uv.x());
        u_hi = std::max(u_hi, uv.x());
        v_lo = std::min(v_lo, uv.y());
        v_hi = std::max(v_hi, uv.y());
      }
    }
    const double m = options.margin_px;
    const double lo_u = std::max(u_lo - m, -1.0), hi_u = std::min(u_hi + m, camera.width + 1.0);
    const double lo_v = std::max(v_lo - m, -1.0), hi_v = std::min(v_hi + m, camera.height + 1.0);
    if (lo_u >= hi_u || lo_v >= hi_v) continue;
    const int u0 = static_cast<int>(std::floor(lo_u)), v0 = static_cast<int>(std::floor(lo_v));
    const int u1 = static_cast<int>(std::ceil(hi_u)), v1 = static_cast<int>(std::ceil(hi_v));
    rects.emplace_back(u0, v0, u1 - u0 + 1, v1 - v0 + 1);
  }
  return Merge(std::move(rects), options.merge_gap_px, cv::Rect(0, 0, camera.width, camera.height));
}

}  // namespace otslam::sim
