// The detector on rendered photos with ground truth (tests/support/marker_scene.h): what it must
// always do. The statistical quality bars are in detector_quality_test.cc.
#include "core/markers/detector.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/markers/order_type.h"
#include "tests/support/detection_scoring.h"
#include "tests/support/marker_scene.h"

namespace otslam::markers {
namespace {

using test_support::MarkerArt;
using test_support::PlacedMarker;
using test_support::Scene;
using test_support::SceneOptions;

std::shared_ptr<const MarkerArt> Art(int id) {
  return std::make_shared<MarkerArt>(test_support::OrderTypeArt(id));
}

TEST(Detector, FindsSixMarkersWithRepeatedIds) {
  const camera::CameraModel camera = camera::ThesisCamera();
  std::mt19937 rng(1);
  const auto poses = test_support::RandomLayout(camera, 6, 0.1, {}, rng);
  ASSERT_EQ(poses.size(), 6u);
  const int ids[6] = {1, 2, 3, 4, 1, 1};
  std::vector<PlacedMarker> placed;
  for (int i = 0; i < 6; ++i) placed.push_back({ids[i], Art(ids[i]), 0.1, poses[i]});
  const Scene scene = RenderScene(camera, placed, SceneOptions{});
  DetectorStageTimes times;
  const auto detections = DetectMarkers(scene.image, camera, DefaultDetectorOptions(), &times);
  const auto score = test_support::ScoreDetections(camera, scene, detections);
  EXPECT_EQ(score.false_positives, 0);
  EXPECT_EQ(score.wrong_ids, 0);
  for (const auto& m : score.markers) {
    ASSERT_GE(m.detection, 0) << "marker " << m.truth << " missed";
    for (double e : m.point_error_px) EXPECT_LT(e, 0.6) << "marker " << m.truth;
  }
  // Three of ID 1, counted left to right.
  std::vector<int> ones;
  for (const auto& d : detections) {
    if (d.id == 1) ones.push_back(d.index_in_photo);
  }
  EXPECT_EQ(ones, (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(std::is_sorted(detections.begin(), detections.end(),
                             [](auto& a, auto& b) { return a.centroid.x() < b.centroid.x(); }));
  EXPECT_GT(times.TotalMs(), 0.0);
  EXPECT_EQ(times.Stages().size(), 8u);
}

TEST(Detector, FrontalUprightMarkerHasIdentityRotation) {
  const camera::CameraModel camera = camera::ThesisCamera();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  SceneOptions options;
  options.clutter_shapes = 0;
  const Scene scene = RenderScene(camera, {{2, Art(2), 0.1, pose}}, options);
  const auto detections = DetectMarkers(scene.image, camera, DefaultDetectorOptions());
  ASSERT_EQ(detections.size(), 1u);
  const MarkerDetection& d = detections[0];
  EXPECT_EQ(d.id, 2);
  EXPECT_EQ(d.index_in_photo, 0);
  EXPECT_LT(Eigen::AngleAxisd(d.T_camera_marker.linear()).angle(), 2.0 * M_PI / 180.0);
  EXPECT_NEAR(d.T_camera_marker.translation().z(), 0.5, 0.005);
  EXPECT_GT(d.ambiguity, 0.0);
  EXPECT_LE(d.ambiguity, 1.0);
  EXPECT_LT(d.rms_px, 0.3);
}

// A lamp on one side: the dark end of the image is darker than the white of the markers at the
// bright end, so no single threshold separates them. Over the scenes of seeds 1-30 where that
// holds (8 of them), every marker whose quiet zone is 30 grey levels or more above its ink is
// found, and nearly all of the rest: down to 20 levels (the paper at 12 % of the light), only
// two markers at 22 and 23 levels were missed when this was written.
TEST(Detector, SurvivesStrongIlluminationGradient) {
  const camera::CameraModel camera = camera::ThesisCamera();
  int scenes = 0, markers = 0, found = 0;
  for (uint32_t seed = 1; seed <= 30; ++seed) {
    std::mt19937 rng(4);
    test_support::LayoutRange range;
    range.min_side_px = 45;
    const auto poses = test_support::RandomLayout(camera, 6, 0.1, range, rng);
    std::vector<PlacedMarker> placed;
    for (size_t i = 0; i < poses.size(); ++i)
      placed.push_back({1 + static_cast<int>(i % 4), Art(1 + i % 4), 0.1, poses[i]});
    SceneOptions options;
    options.gain_min = 0.12;
    options.ink_grey = 50;
    options.seed = seed;
    const Scene scene = RenderScene(camera, placed, options);
    auto grey_at = [&](const test_support::TruthMarker& m, double f) {
      const Eigen::Vector2d p = m.centre_px + f * (m.square_corners[2] - m.centre_px);
      return static_cast<int>(scene.image.at<uint8_t>(cvRound(p.y()), cvRound(p.x())));
    };
    int darkest_white = 255, brightest_black = 0;
    for (const auto& m : scene.markers) {
      darkest_white = std::min(darkest_white, grey_at(m, 1.25));     // quiet zone
      brightest_black = std::max(brightest_black, grey_at(m, 0.6));  // inside the square
    }
    if (darkest_white >= brightest_black) continue;  // a single threshold would do
    ++scenes;
    const auto score = test_support::ScoreDetections(
        camera, scene, DetectMarkers(scene.image, camera, DefaultDetectorOptions()));
    for (size_t i = 0; i < score.markers.size(); ++i) {
      const int contrast = grey_at(scene.markers[i], 1.25) - grey_at(scene.markers[i], 0.6);
      const bool detected = score.markers[i].detection >= 0;
      ++markers;
      found += detected;
      if (contrast >= 30) {
        EXPECT_TRUE(detected) << "seed " << seed << " marker " << i << ", contrast " << contrast;
      }
    }
    EXPECT_EQ(score.false_positives, 0) << "seed " << seed;
    EXPECT_EQ(score.wrong_ids, 0) << "seed " << seed;
  }
  ASSERT_GE(scenes, 5);
  EXPECT_GE(found, 0.9 * markers);
}

TEST(Detector, WellFormedMarkerOfAnotherOrderTypeIsIdFive) {
  // Triangle vertices in another cell of the arrangement than any of Table 2.1's.
  PointSet model = MarkerModelPoints(1);
  model[2] = {40, 200};
  model[3] = {110, 215};
  ASSERT_EQ(IdentifyMarker(model)->id, kUnknownMarkerId);
  const int square = 400, quiet = 100;
  MarkerArt art{cv::Mat(square + 2 * quiet, square + 2 * quiet, CV_8UC1, cv::Scalar(255)),
                cv::Rect2d(quiet, quiet, square, square)};
  cv::rectangle(art.bitmap, cv::Rect(quiet, quiet, square, square), cv::Scalar(0), cv::FILLED);
  auto px = [&](const Eigen::Vector2d& m) {
    return cv::Point(static_cast<int>(quiet + m.x() * square / 255),
                     static_cast<int>(quiet + m.y() * square / 255));
  };
  const cv::Point triangle[3] = {px(model[2]), px(model[3]), px({127.5, 127.5})};
  cv::fillConvexPoly(art.bitmap, triangle, 3, cv::Scalar(255), cv::LINE_AA);
  const camera::CameraModel camera = camera::ThesisCamera();
  const Eigen::Isometry3d pose =
      test_support::MarkerPoseOnRay(camera, {300, 250}, 0.6, 0.4, 0.3, 1.0);
  const Scene scene = RenderScene(
      camera, {{kUnknownMarkerId, std::make_shared<MarkerArt>(art), 0.1, pose}}, SceneOptions{});
  const auto detections = DetectMarkers(scene.image, camera, DefaultDetectorOptions());
  ASSERT_EQ(detections.size(), 1u);
  EXPECT_EQ(detections[0].id, kUnknownMarkerId);
  // Its pose comes from the square alone: the distance is right.
  EXPECT_NEAR(detections[0].T_camera_marker.translation().norm(), 0.6, 0.01);
}

// A print seen mirrored (through the back of a transparency, or a camera set to flip its image)
// must not pass for its marker with wrong labels. Markers 1 and 3 are chiral: the mirror image has
// another order type. Marker 4's mirror image keeps the order type but not the triangle's shape:
// under the labels the order type gives, its triangle sits far from the model's, so it is not
// taken for marker 4 (before the triangle was held to the model, small mirrored 4s passed with
// mirrored labels and a wrong pose). Marker 2 is symmetric: its mirror image is marker 2.
TEST(Detector, MirroredPrintsAreNotTakenForTheirMarker) {
  const camera::CameraModel camera = camera::ThesisCamera();
  for (int id = 1; id <= kNumMarkerIds; ++id) {
    auto art = std::make_shared<MarkerArt>(test_support::OrderTypeArt(id));
    cv::flip(art->bitmap, art->bitmap, 1);  // the quiet zone is even, so the square stays put
    for (int view = 0; view < 6; ++view) {
      const Eigen::Isometry3d pose =
          test_support::MarkerPoseOnRay(camera, {150.0 + 70 * view, 120.0 + 45 * view},
                                        0.6 + 0.25 * view, 0.7 * view, 0.15 * view, 1.1 * view);
      SceneOptions options;
      options.seed = 40 + view;
      const Scene scene = RenderScene(camera, {{id, art, 0.1, pose}}, options);
      const auto detections = DetectMarkers(scene.image, camera, DefaultDetectorOptions());
      if (id != 2) {
        for (const auto& d : detections) {
          EXPECT_TRUE(d.id == kUnknownMarkerId) << "mirrored " << id << " read as " << d.id;
        }
        continue;
      }
      // The mirrored 2 is the print itself: found, with the labels of what is seen.
      const auto score = test_support::ScoreDetections(camera, scene, detections);
      ASSERT_EQ(score.markers.size(), 1u);
      EXPECT_GE(score.markers[0].detection, 0) << "view " << view;
      for (double e : score.markers[0].point_error_px) EXPECT_LT(e, 0.6) << "view " << view;
    }
  }
}

TEST(Detector, TakesBgrAndLargerImagesWithTheCameraScaled) {
  const camera::CameraModel camera = camera::ThesisCamera();
  const camera::CameraModel big = camera.ScaledTo(1280, 960);
  std::mt19937 rng(2);
  test_support::LayoutRange range;
  range.min_side_px = 80;
  range.max_side_px = 200;
  const auto poses = test_support::RandomLayout(big, 3, 0.1, range, rng);
  std::vector<PlacedMarker> placed;
  for (size_t i = 0; i < poses.size(); ++i) placed.push_back({3, Art(3), 0.1, poses[i]});
  const Scene scene = RenderScene(big, placed, SceneOptions{});
  cv::Mat bgr;
  cv::cvtColor(scene.image, bgr, cv::COLOR_GRAY2BGR);
  const auto detections = DetectMarkers(bgr, camera, DefaultDetectorOptions());  // 640x480 model
  const auto score = test_support::ScoreDetections(big, scene, detections);
  ASSERT_EQ(detections.size(), poses.size());
  for (const auto& m : score.markers) {
    ASSERT_GE(m.detection, 0);
    EXPECT_LT(m.translation_error_m, 0.01);
  }
}

TEST(Detector, RefusesWhatItCannotReadClearly) {
  const camera::CameraModel camera = camera::ThesisCamera();
  EXPECT_THROW(
      DetectMarkers(cv::Mat(480, 480, CV_8UC1, cv::Scalar(0)), camera, DefaultDetectorOptions()),
      std::invalid_argument);
  EXPECT_THROW(
      DetectMarkers(cv::Mat(480, 640, CV_16UC1, cv::Scalar(0)), camera, DefaultDetectorOptions()),
      std::invalid_argument);
  DetectorOptions bad;
  bad.marker_side_m = -1.0;
  EXPECT_THROW(DetectMarkers(cv::Mat(480, 640, CV_8UC1, cv::Scalar(0)), camera, bad),
               std::invalid_argument);
  EXPECT_TRUE(
      DetectMarkers(cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)), camera, DefaultDetectorOptions())
          .empty());
}

TEST(Detector, OptionsAreCheckedAndSizesPerId) {
  std::string why;
  DetectorOptions options = DefaultDetectorOptions();
  EXPECT_TRUE(options.IsValid(&why)) << why;
  EXPECT_DOUBLE_EQ(options.marker_side_m, 0.10);
  options.marker_side_m_by_id[3] = 0.05;
  EXPECT_DOUBLE_EQ(options.SideForId(3), 0.05);
  EXPECT_DOUBLE_EQ(options.SideForId(1), 0.10);
  options.marker_side_m_by_id[7] = 0.05;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("IDs are 1..5"), std::string::npos);
  options = DefaultDetectorOptions();
  options.decimate = 0;
  EXPECT_FALSE(options.IsValid(&why));
}

}  // namespace
}  // namespace otslam::markers
