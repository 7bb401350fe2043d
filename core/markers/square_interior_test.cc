// The triangle found on a square's resampled interior, on rendered photos whose square is known.
#include "core/markers/square_interior.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/markers/marker_model.h"
#include "core/markers/pose.h"
#include "tests/support/marker_scene.h"

namespace otslam::markers {
namespace {

using test_support::MarkerArt;

// Model coordinates -> undistorted normalised coordinates, from the true square corners.
Eigen::Matrix3d TrueModelToXy(const camera::CameraModel& camera,
                              const test_support::TruthMarker& truth) {
  std::vector<Eigen::Vector2d> model = {
      {0, 0}, {kModelSide, 0}, {kModelSide, kModelSide}, {0, kModelSide}};
  std::vector<Eigen::Vector2d> xy;
  for (const auto& p : truth.square_corners) xy.push_back(camera.Undistort(p));
  return *EstimateHomography(model, xy);
}

test_support::Scene OneMarker(const camera::CameraModel& camera, const MarkerArt& art,
                              double distance, double tilt) {
  const Eigen::Isometry3d pose =
      test_support::MarkerPoseOnRay(camera, {320, 240}, distance, 0.3, tilt, 0.8);
  return test_support::RenderScene(camera, {{1, std::make_shared<MarkerArt>(art), 0.1, pose}},
                                   test_support::SceneOptions{});
}

TEST(SquareInterior, FindsEachMarkersTriangleSmallAndTilted) {
  const camera::CameraModel camera = camera::ThesisCamera();
  for (int id = 1; id <= kNumMarkerIds; ++id) {
    // About 40 px across at 60 degrees of tilt, and 100 px frontal.
    for (const auto& [distance, tilt] : {std::pair{1.4, 1.05}, std::pair{0.6, 0.0}}) {
      const auto scene = OneMarker(camera, test_support::OrderTypeArt(id), distance, tilt);
      const auto& truth = scene.markers[0];
      const auto found = FindInteriorTriangle(scene.image, camera, TrueModelToXy(camera, truth),
                                              SquareInteriorOptions{});
      ASSERT_TRUE(found.has_value()) << "marker " << id << " at " << distance << " m";
      const ModelPoints& model = MarkerModelPoints(id);
      const Eigen::Vector2d centre(kModelSide / 2, kModelSide / 2);
      EXPECT_LT((found->vertices[0] - centre).norm(), 6.0) << "marker " << id;
      // The two others in either order.
      const double straight =
          (found->vertices[1] - model[2]).norm() + (found->vertices[2] - model[3]).norm();
      const double crossed =
          (found->vertices[1] - model[3]).norm() + (found->vertices[2] - model[2]).norm();
      EXPECT_LT(std::min(straight, crossed), 12.0) << "marker " << id << " at " << distance;
      const double model_area = 0.5 * std::abs((model[3] - model[2]).x() * (centre - model[2]).y() -
                                               (model[3] - model[2]).y() * (centre - model[2]).x());
      EXPECT_NEAR(found->area / model_area, 1.0, 0.1) << "marker " << id;
      EXPECT_GT(found->outline_area / found->area, 0.85) << "marker " << id;
      EXPECT_LT(found->outline_deviation, 10.0) << "marker " << id;
    }
  }
}

TEST(SquareInterior, ADiscIsNoTriangleAndAPlainSquareHasNone) {
  const camera::CameraModel camera = camera::ThesisCamera();
  MarkerArt art = test_support::OrderTypeArt(1);
  const cv::Rect square(cvRound(art.square.x), cvRound(art.square.y), cvRound(art.square.width),
                        cvRound(art.square.height));
  cv::rectangle(art.bitmap, square, cv::Scalar(0), cv::FILLED);
  const auto plain = OneMarker(camera, art, 0.6, 0.3);
  EXPECT_FALSE(FindInteriorTriangle(plain.image, camera, TrueModelToXy(camera, plain.markers[0]),
                                    SquareInteriorOptions{})
                   .has_value());
  cv::circle(art.bitmap, (square.tl() + square.br()) / 2 + cv::Point(0, square.height / 6),
             square.width / 6, cv::Scalar(255), cv::FILLED);
  const auto disc = OneMarker(camera, art, 0.6, 0.3);
  const auto found = FindInteriorTriangle(
      disc.image, camera, TrueModelToXy(camera, disc.markers[0]), SquareInteriorOptions{});
  ASSERT_TRUE(found.has_value());
  // A disc fills far more than the triangle through three points of its rim.
  EXPECT_GT(found->outline_area / found->area, 1.5);
}

}  // namespace
}  // namespace otslam::markers
