// Borders of the dark regions for the detector's candidate search and of the light region in a
// square's resampled interior. cv::findContours took a quarter of the detector's instructions on
// its benchmark (65 of 269 million on 30 frames): it compares every pixel with the last and
// builds a sequence, a tree node and a vector for each of the thousands of speckle borders of a
// textured floor. This follows the same borders (Suzuki and Abe's algorithm exactly as OpenCV 4
// runs it: the same start pixels, turns and points, in the same order, so the detector's output
// does not change) but finds the changes between inside and outside a word of 64 pixels at a
// time, into buffers kept from one image to the next, keeping the points of the outer borders
// only and of the holes only their areas (30 million).
#pragma once

#include <cstdint>
#include <limits>
#include <opencv2/core/mat.hpp>
#include <vector>

namespace otslam::markers {

// The outer border of one 8-connected region of non-zero pixels.
struct RegionBorder {
  int first_point = 0;  // into RegionBorders::points()
  int point_count = 0;
  // Of the polygon through the border's points (cv::contourArea's value: the points are
  // integers, so the shoelace sum is exact).
  double area = 0.0;
  // The smallest positive area of the region's holes' borders (each the polygon through the
  // region's pixels around a hole, as cv::contourArea of findContours' hole contour), or
  // infinity when it has none.
  double smallest_hole_area = std::numeric_limits<double>::infinity();
};

class RegionBorders {
 public:
  // How the points of a border are kept: every pixel (cv::CHAIN_APPROX_NONE) or only where the
  // direction changes (cv::CHAIN_APPROX_SIMPLE).
  enum class Points { kAll, kCorners };

  // The borders of `binary` (CV_8UC1, non-zero is inside), in the order cv::findContours lists
  // the outer ones (the last found first). Regions inside another region's hole are listed too,
  // as with cv::RETR_CCOMP.
  void Find(const cv::Mat& binary, Points points);

  const std::vector<RegionBorder>& outer() const { return outer_; }
  // A border's points as a cv::Mat header (N x 1, CV_32SC2) over this object's buffer, valid
  // until the next Find.
  cv::Mat PointsOf(const RegionBorder& border) const;

 private:
  template <bool kAllPoints>
  void FindImpl(const cv::Mat& binary);
  // Follows the border that starts at padded pixel `start` (kind given) and labels it `id`;
  // returns the polygon's doubled signed area.
  template <bool kAllPoints>
  int64_t Follow(int start, bool is_hole, int id, bool keep_points);

  int width_ = 0, height_ = 0, stride_ = 0;
  // The image with a border of zeros; 0 outside, 1 inside and not yet on a followed border, 2 on
  // one, 3 on one as its right-hand end (where a row's run of inside pixels ends).
  std::vector<uint8_t> state_;
  std::vector<uint64_t> inside_bits_;  // per row of the image, bit x: pixel x is inside
  std::vector<int32_t> label_;         // the border that marked a pixel last, where state_ >= 2
  // Per border followed (its label), the index into found_ of its region's outer border.
  std::vector<int> region_of_;
  std::vector<RegionBorder> found_;  // the outer borders in the order found
  std::vector<RegionBorder> outer_;
  std::vector<cv::Point> points_;
};

}  // namespace otslam::markers
