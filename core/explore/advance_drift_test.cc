#include "core/explore/advance_drift.h"

#include <gtest/gtest.h>

#include <cmath>

namespace otslam::explore {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(AdvanceDrift, SaysNothingUntilEnoughSamples) {
  AdvanceDrift drift;
  drift.Add(10.0 * kDeg, 0.234);
  drift.Add(10.0 * kDeg, 0.234);
  EXPECT_FALSE(drift.RatePerM());
  drift.Add(10.0 * kDeg, 0.234);
  ASSERT_TRUE(drift.RatePerM());
  EXPECT_NEAR(*drift.RatePerM(), 10.0 * kDeg / 0.234, 1e-12);
}

TEST(AdvanceDrift, LeavesOutShortMovesAndOneOddSample) {
  AdvanceDrift drift;
  EXPECT_FALSE(drift.Add(5.0 * kDeg, 0.03));  // the marker's pose noise, not the motion
  EXPECT_EQ(drift.samples(), 0u);
  drift.Add(5.0 * kDeg, 0.2);
  drift.Add(25.0 * kDeg, 0.2);  // a mismatched reference
  drift.Add(6.0 * kDeg, 0.2);
  EXPECT_NEAR(*drift.RatePerM(), 6.0 * kDeg / 0.2, 1e-12);
}

TEST(AdvanceDrift, ABackwardMoveCurvesTheOtherWay) {
  AdvanceDrift drift;
  for (int i = 0; i < 3; ++i) drift.Add(-4.0 * kDeg, -0.1);  // reversing turns right
  EXPECT_NEAR(*drift.RatePerM(), 40.0 * kDeg, 1e-12);
}

TEST(AdvanceDrift, KeepsOnlyTheLastSamples) {
  AdvanceDrift drift;
  for (size_t i = 0; i < AdvanceDrift::kKeptSamples; ++i) drift.Add(0.0, 0.2);
  for (size_t i = 0; i < AdvanceDrift::kKeptSamples / 2 + 1; ++i) drift.Add(4.0 * kDeg, 0.2);
  EXPECT_NEAR(*drift.RatePerM(), 20.0 * kDeg, 1e-12);
  EXPECT_EQ(drift.samples(), AdvanceDrift::kKeptSamples);
}

}  // namespace
}  // namespace otslam::explore
