#include "core/navigate/occupancy_grid.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace otslam::navigate {

bool GridOptions::IsValid(std::string* error) const {
  if (!(cell_m >= 0.005 && cell_m <= 0.2) || !(robot_radius_m > 0.0) || !(safety_margin_m >= 0.0) ||
      !(border_m >= 0.0)) {
    *error =
        "grid: cell_m in 0.005..0.2, robot_radius_m positive, safety_margin_m and border_m not "
        "negative";
    return false;
  }
  return true;
}

OccupancyGrid::OccupancyGrid(const Layout& layout, const GridOptions& options)
    : options_(options), required_m_(options.robot_radius_m + options.safety_margin_m) {
  Eigen::Vector2d lo, hi;
  layout.Bounds(&lo, &hi);
  assert(lo.x() <= hi.x() && lo.y() <= hi.y());
  origin_ = lo - Eigen::Vector2d::Constant(options.border_m);
  const Eigen::Vector2d size = hi - lo + Eigen::Vector2d::Constant(2 * options.border_m);
  width_ = static_cast<int>(std::ceil(size.x() / options.cell_m)) + 1;
  height_ = static_cast<int>(std::ceil(size.y() / options.cell_m)) + 1;

  // Drawn with OpenCV in fixed point (4 fractional bits) so thin walls stay connected.
  cv::Mat obstacles(height_, width_, CV_8UC1, cv::Scalar(0));
  constexpr int kShift = 4;
  const auto px = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d c = (p - origin_) / options.cell_m - Eigen::Vector2d::Constant(0.5);
    return cv::Point(static_cast<int>(std::lround(c.x() * (1 << kShift))),
                     static_cast<int>(std::lround(c.y() * (1 << kShift))));
  };
  for (const Segment& s : layout.walls)
    cv::line(obstacles, px(s.a), px(s.b), cv::Scalar(255), 1, cv::LINE_8, kShift);
  for (const auto& box : layout.boxes) {
    std::vector<cv::Point> corners;
    for (const Eigen::Vector2d& p : box) corners.push_back(px(p));
    cv::fillConvexPoly(obstacles, corners, cv::Scalar(255), cv::LINE_8, kShift);
  }
  // The grid's edge counts as an obstacle: nothing is known beyond it.
  cv::rectangle(obstacles, cv::Rect(0, 0, width_, height_), cv::Scalar(255), 1);

  cv::Mat free = obstacles == 0;
  cv::Mat distance;
  cv::distanceTransform(free, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  occupied_.resize(static_cast<size_t>(width_) * height_);
  clearance_m_.resize(occupied_.size());
  for (int j = 0; j < height_; ++j) {
    for (int i = 0; i < width_; ++i) {
      occupied_[Index(i, j)] = obstacles.at<std::uint8_t>(j, i) != 0;
      clearance_m_[Index(i, j)] = distance.at<float>(j, i) * static_cast<float>(options.cell_m);
    }
  }
}

Eigen::Vector2i OccupancyGrid::CellOf(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d c = (p - origin_) / options_.cell_m;
  return {static_cast<int>(std::floor(c.x())), static_cast<int>(std::floor(c.y()))};
}

Eigen::Vector2d OccupancyGrid::CentreOf(int i, int j) const {
  return origin_ + options_.cell_m * Eigen::Vector2d(i + 0.5, j + 0.5);
}

double OccupancyGrid::ClearanceAt(const Eigen::Vector2d& p) const {
  const Eigen::Vector2i c = CellOf(p);
  return Contains(c.x(), c.y()) ? Clearance(c.x(), c.y()) : 0.0;
}

bool OccupancyGrid::SafeAt(const Eigen::Vector2d& p) const {
  const Eigen::Vector2i c = CellOf(p);
  return Safe(c.x(), c.y());
}

bool OccupancyGrid::SegmentSafe(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  // Samples at a quarter cell: no cell the segment crosses is skipped.
  const double length = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.25 * options_.cell_m))));
  for (int k = 0; k <= steps; ++k) {
    if (!SafeAt(a + (b - a) * (static_cast<double>(k) / steps))) return false;
  }
  return true;
}

}  // namespace otslam::navigate
