// The quality bars on rendered photos (tests/support/detector_quality.h), with counts
// small enough for ctest under ASan; bench/detector_bench --quality runs the same sweeps with the
// full counts (200 frames of six markers, 200 clutter photos, 200 poses per distance).
#include "tests/support/detector_quality.h"

#include <gtest/gtest.h>

namespace otslam::markers {
namespace {

const camera::CameraModel kCamera = camera::ThesisCamera();

TEST(DetectorQuality, NoFalsePositiveOnClutter) {
  EXPECT_EQ(test_support::ClutterFalsePositives(kCamera, 40, 23), 0);
}

TEST(DetectorQuality, DetectionRateFortyPixelsAndMoreTiltsToSixtyDegrees) {
  const auto sweep = test_support::DetectionSweep(kCamera, 10, -1.0, 27);
  ASSERT_GT(sweep.markers, 40);
  EXPECT_GE(sweep.detected, 0.995 * sweep.markers) << sweep.detected << " of " << sweep.markers;
  EXPECT_EQ(sweep.wrong_ids, 0);
  EXPECT_EQ(sweep.false_positives, 0);
}

TEST(DetectorQuality, PointErrorAtNoiseSigmaTwo) {
  const auto sweep = test_support::DetectionSweep(kCamera, 10, 2.0, 26);
  ASSERT_GT(sweep.point_errors_px.size(), 300u);  // 10 photos of six markers, six points each
  EXPECT_LE(test_support::Median(sweep.point_errors_px), 0.1);
  EXPECT_LE(test_support::Percentile(sweep.point_errors_px, 0.95), 0.3);
  EXPECT_EQ(sweep.wrong_ids, 0);
  EXPECT_EQ(sweep.false_positives, 0);
}

TEST(DetectorQuality, PoseTranslationErrorNearAndFar) {
  EXPECT_LE(test_support::Median(test_support::PoseTranslationErrors(kCamera, 0.5, 8, 24)), 0.005);
  EXPECT_LE(test_support::Median(test_support::PoseTranslationErrors(kCamera, 1.5, 8, 25)), 0.02);
}

}  // namespace
}  // namespace otslam::markers
