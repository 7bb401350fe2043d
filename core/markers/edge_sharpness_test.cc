// The square's edge width on printed marker bitmaps, sharp and smeared along a line as a
// moving camera smears them (the simulator's motion-blur fault does the same).
#include "core/markers/edge_sharpness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace otslam::markers {
namespace {

constexpr int kSquarePx = 60;
constexpr int kQuietPx = 15;

// A marker print of `id` on a mid-grey wall, and its detection's points where the print puts
// them (model 0..255 across the square's pixels; pixel centres at integer coordinates).
struct Print {
  cv::Mat grey;
  MarkerDetection detection;
};

Print MakePrint(int id) {
  Print print;
  const cv::Mat bitmap = RenderMarkerBitmap(id, kSquarePx, kQuietPx);
  print.grey = cv::Mat(bitmap.rows + 60, bitmap.cols + 60, CV_8UC1, cv::Scalar(120));
  bitmap.copyTo(print.grey(cv::Rect(30, 30, bitmap.cols, bitmap.rows)));
  print.detection.id = id;
  const ModelPoints& model = MarkerModelPoints(id);
  for (int i = 0; i < kPointsPerMarker; ++i) {
    print.detection.points[i] =
        Eigen::Vector2d::Constant(30 + kQuietPx - 0.5) + model[i] * (kSquarePx / kModelSide);
  }
  return print;
}

// Smeared along a line of `length_px` at `angle_deg` from the image's x axis.
cv::Mat Smear(const cv::Mat& grey, double length_px, double angle_deg) {
  const int size = static_cast<int>(std::ceil(length_px)) | 1;
  cv::Mat kernel = cv::Mat::zeros(size, size, CV_32F);
  const double c = std::cos(angle_deg * M_PI / 180.0), s = std::sin(angle_deg * M_PI / 180.0);
  const cv::Point2d centre(size / 2, size / 2);
  cv::line(kernel, centre - 0.5 * length_px * cv::Point2d(c, s),
           centre + 0.5 * length_px * cv::Point2d(c, s), cv::Scalar(1.0), 1, cv::LINE_AA);
  kernel /= cv::sum(kernel)[0];
  cv::Mat smeared;
  cv::filter2D(grey, smeared, -1, kernel, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
  return smeared;
}

TEST(EdgeSharpness, SharpPrintsHaveNarrowEdges) {
  for (int id = 1; id <= kNumMarkerIds; ++id) {
    const Print print = MakePrint(id);
    const std::optional<double> width = WidestSquareEdgePx(print.grey, print.detection);
    ASSERT_TRUE(width) << id;
    EXPECT_LT(*width, 2.0) << id;
    EXPECT_GT(*width, 0.5) << id;
  }
}

TEST(EdgeSharpness, ASmearWidensTheEdgesAcrossIt) {
  // Whatever the smear's direction, one pair of edges lies within 45 degrees across it.
  const Print print = MakePrint(2);
  for (double angle : {0.0, 30.0, 45.0, 90.0, 135.0, 170.0}) {
    const cv::Mat smeared = Smear(print.grey, 8.0, angle);
    const std::optional<double> width = WidestSquareEdgePx(smeared, print.detection);
    ASSERT_TRUE(width) << angle;
    EXPECT_GT(*width, 8.0 * std::cos(M_PI / 4.0)) << angle;
    EXPECT_LT(*width, 10.0) << angle;
  }
  // A short smear (its anti-aliased kernel three pixels wide) widens the edge by about that.
  const double sharp = *WidestSquareEdgePx(print.grey, print.detection);
  const double short_smear = *WidestSquareEdgePx(Smear(print.grey, 2.0, 0.0), print.detection);
  EXPECT_GT(short_smear, sharp + 1.0);
  EXPECT_LT(short_smear, sharp + 3.0);
}

TEST(EdgeSharpness, UnknownIdsAndSquaresOutsideThePhotoAreNotMeasured) {
  Print print = MakePrint(1);
  print.detection.id = kUnknownMarkerId;
  EXPECT_FALSE(WidestSquareEdgePx(print.grey, print.detection));
  print.detection.id = 1;
  for (Eigen::Vector2d& p : print.detection.points) p += Eigen::Vector2d(500.0, 0.0);
  EXPECT_FALSE(WidestSquareEdgePx(print.grey, print.detection));
}

}  // namespace
}  // namespace otslam::markers
