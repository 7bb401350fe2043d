#include "core/explore/loop_area.h"

#include <gtest/gtest.h>

namespace otslam::explore {
namespace {

TEST(LoopArea, ALoopRoundTheArenaEnclosesItsArea) {
  LoopArea loop;
  EXPECT_EQ(loop.Enclosed(), 0.0);
  // Counter-clockwise round a 1.4 x 0.6 m rectangle, not yet back at the start: the closing
  // segment counts.
  for (auto [x, y] : {std::pair{0.0, 0.0}, {1.4, 0.0}, {1.4, 0.6}, {0.0, 0.6}}) loop.Add(x, y);
  EXPECT_NEAR(loop.Enclosed(), 0.84, 1e-12);
  LoopArea clockwise;
  for (auto [x, y] : {std::pair{0.0, 0.0}, {0.0, 0.6}, {1.4, 0.6}, {1.4, 0.0}}) clockwise.Add(x, y);
  EXPECT_NEAR(clockwise.Enclosed(), 0.84, 1e-12);
}

TEST(LoopArea, ToAndFroEnclosesNothing) {
  LoopArea loop;
  for (int pass = 0; pass < 3; ++pass) {
    loop.Add(0.0, 0.0);
    loop.Add(1.5, 0.0);
  }
  EXPECT_NEAR(loop.Enclosed(), 0.0, 1e-12);
}

}  // namespace
}  // namespace otslam::explore
