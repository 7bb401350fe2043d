#include "core/markers/marker_model.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

namespace otslam::markers {
namespace {

TEST(MarkerModel, TableOneCornersAreTheSquare) {
  for (int id = 1; id <= kNumMarkerIds; ++id) {
    const ModelPoints& p = MarkerModelPoints(id);
    for (int i : {0, 1, 4, 5}) {
      EXPECT_TRUE(p[i].x() == 0 || p[i].x() == 255) << "marker " << id << " point " << i;
      EXPECT_TRUE(p[i].y() == 0 || p[i].y() == 255) << "marker " << id << " point " << i;
    }
  }
  EXPECT_EQ(MarkerModelPoints(1)[2], Eigen::Vector2d(145, 18));
  EXPECT_EQ(MarkerModelPoints(4)[3], Eigen::Vector2d(127, 25));
}

TEST(MarkerModel, MarkerFrameIsCentredInMetres) {
  const auto points = MarkerFramePoints(1, 0.10);
  EXPECT_NEAR(points[0].x(), -0.05, 1e-12);  // model (0,0): top-left corner as printed
  EXPECT_NEAR(points[0].y(), -0.05, 1e-12);
  EXPECT_NEAR(points[4].x(), 0.05, 1e-12);  // model (255,255)
  EXPECT_NEAR(points[4].y(), 0.05, 1e-12);
}

TEST(MarkerModel, BitmapHasQuietZoneSquareAndTriangle) {
  const cv::Mat image = RenderMarkerBitmap(1, 255, 40);
  ASSERT_EQ(image.rows, 335);
  EXPECT_EQ(image.at<uint8_t>(10, 10), 255);           // quiet zone
  EXPECT_EQ(image.at<uint8_t>(40 + 200, 40 + 30), 0);  // inside the square, off the triangle
  // The triangle's centroid: (145 + 92 + 127.5) / 3, (18 + 54 + 127.5) / 3.
  EXPECT_EQ(image.at<uint8_t>(40 + 66, 40 + 121), 255);
}

// The triangle's grey area matches the model's triangle: the bitmap's edges sit where the model
// says, to a small fraction of a pixel (an anti-aliased fill that grows shapes by a pixel would
// add about 10 % here).
TEST(MarkerModel, BitmapTriangleHasTheModelsArea) {
  for (int id = 1; id <= kNumMarkerIds; ++id) {
    const int square = 255;
    const cv::Mat image = RenderMarkerBitmap(id, square, 10);
    const cv::Mat inside = image(cv::Rect(10, 10, square, square));
    const double white = cv::sum(inside)[0] / 255.0;
    const ModelPoints& p = MarkerModelPoints(id);
    const Eigen::Vector2d c(127.5, 127.5);
    const Eigen::Vector2d u = p[2] - c, v = p[3] - c;
    const double area = 0.5 * std::abs(u.x() * v.y() - u.y() * v.x());
    EXPECT_NEAR(white, area, 0.01 * area) << "marker " << id;
  }
}

}  // namespace
}  // namespace otslam::markers
