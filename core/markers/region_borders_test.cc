// The borders found must be cv::findContours' exactly (points, order, hole areas): the detector
// reads candidates from them and must report what it reported with OpenCV's.
#include "core/markers/region_borders.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace otslam::markers {
namespace {

// Speckle at several densities over rings, bars and blobs, like a thresholded textured floor
// with markers on it; the image's edges are covered too.
cv::Mat RandomBinary(int seed, cv::Size size) {
  cv::RNG rng(seed);
  cv::Mat image(size, CV_8UC1, cv::Scalar(0));
  const int shapes = rng.uniform(0, 40);
  for (int k = 0; k < shapes; ++k) {
    const cv::Point centre(rng.uniform(-5, size.width + 5), rng.uniform(-5, size.height + 5));
    const int radius = rng.uniform(1, 40);
    const int thickness = rng.uniform(0, 3) == 0 ? cv::FILLED : rng.uniform(1, 6);
    if (rng.uniform(0, 2) == 0) {
      cv::circle(image, centre, radius, cv::Scalar(255), thickness);
    } else {
      const cv::Point corner(centre.x + rng.uniform(-40, 40), centre.y + rng.uniform(-40, 40));
      cv::rectangle(image, centre, corner, cv::Scalar(rng.uniform(0, 2) * 255), thickness);
    }
  }
  const double density = rng.uniform(0.0, 0.6);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      if (rng.uniform(0.0, 1.0) < density * 0.3) image.at<uint8_t>(y, x) ^= 255;
    }
  }
  return image;
}

std::vector<cv::Point> ToVector(const cv::Mat& points) {
  return std::vector<cv::Point>(points.begin<cv::Point>(), points.end<cv::Point>());
}

TEST(RegionBorders, OuterBordersAndHolesAreFindContoursCcompSimple) {
  RegionBorders borders;
  int with_holes = 0;  // the test must see them
  for (int seed = 1; seed <= 300; ++seed) {
    const cv::Size size(seed % 7 == 0 ? 3 : 20 + seed % 90, seed % 11 == 0 ? 2 : 15 + seed % 70);
    const cv::Mat image = RandomBinary(seed, size);
    std::vector<std::vector<cv::Point>> contours;
    std::vector<cv::Vec4i> hierarchy;
    cv::findContours(image, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
    borders.Find(image, RegionBorders::Points::kCorners);
    size_t next = 0;
    for (size_t i = 0; i < contours.size(); ++i) {
      if (hierarchy[i][3] >= 0) continue;
      ASSERT_LT(next, borders.outer().size()) << "seed " << seed;
      const RegionBorder& mine = borders.outer()[next++];
      ASSERT_EQ(ToVector(borders.PointsOf(mine)), contours[i]) << "seed " << seed << " outer " << i;
      EXPECT_EQ(mine.area, std::abs(cv::contourArea(contours[i]))) << "seed " << seed;
      double smallest = std::numeric_limits<double>::infinity();
      for (int j = hierarchy[i][2]; j >= 0; j = hierarchy[j][0]) {
        const double area = std::abs(cv::contourArea(contours[j]));
        if (area > 0.0) smallest = std::min(smallest, area);
      }
      EXPECT_EQ(mine.smallest_hole_area, smallest) << "seed " << seed << " outer " << i;
      with_holes += std::isfinite(smallest) ? 1 : 0;
    }
    EXPECT_EQ(next, borders.outer().size()) << "seed " << seed;
  }
  EXPECT_GT(with_holes, 300);
}

// With every point kept, OpenCV's outermost borders (RETR_EXTERNAL) are among ours in the same
// order (ours also lists regions inside holes, each smaller than the region around it), so the
// largest is the same border.
TEST(RegionBorders, OutermostBordersAreFindContoursExternalNone) {
  RegionBorders borders;
  size_t nested = 0;  // the test must see them
  for (int seed = 1; seed <= 300; ++seed) {
    const cv::Mat image = RandomBinary(1000 + seed, cv::Size(64, 64));
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(image, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    borders.Find(image, RegionBorders::Points::kAll);
    size_t next = 0;
    for (const auto& contour : contours) {
      while (next < borders.outer().size() &&
             ToVector(borders.PointsOf(borders.outer()[next])) != contour) {
        ++next;
      }
      ASSERT_LT(next, borders.outer().size()) << "seed " << seed;
      EXPECT_EQ(borders.outer()[next].area, cv::contourArea(contour)) << "seed " << seed;
      ++next;
    }
    auto largest = [](const auto& list, auto area_of) {
      int best = -1;
      double best_area = 0.0;
      for (size_t i = 0; i < list.size(); ++i) {
        if (area_of(list[i]) > best_area) {
          best_area = area_of(list[i]);
          best = static_cast<int>(i);
        }
      }
      return best;
    };
    nested += borders.outer().size() - contours.size();
    const int theirs = largest(contours, [](const auto& c) { return cv::contourArea(c); });
    const int ours = largest(borders.outer(), [](const RegionBorder& b) { return b.area; });
    ASSERT_EQ(theirs < 0, ours < 0) << "seed " << seed;
    if (theirs >= 0) {
      EXPECT_EQ(ToVector(borders.PointsOf(borders.outer()[ours])), contours[theirs])
          << "seed " << seed;
    }
  }
  EXPECT_GT(nested, 800u);
}

}  // namespace
}  // namespace otslam::markers
