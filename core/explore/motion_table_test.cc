#include "core/explore/motion_table.h"

#include <gtest/gtest.h>

#include <cmath>

namespace otslam::explore {
namespace {

TEST(MotionTable, ReadsTheThesisTablesBothWays) {
  const MotionTable advance = ThesisAdvanceTable();
  std::string why;
  ASSERT_TRUE(advance.IsValid(&why)) << why;
  EXPECT_NEAR(advance.AmountFor(0.5), 0.234, 1e-12);  // Table 3.5
  EXPECT_NEAR(advance.AmountFor(0.55), (0.234 + 0.291) / 2, 1e-12);
  EXPECT_NEAR(advance.AmountFor(0.05), 0.0325 / 2, 1e-12);
  EXPECT_DOUBLE_EQ(advance.LongestStepWithin(0.20), 0.4);  // 18.8 cm fits, 23.4 does not
  EXPECT_DOUBLE_EQ(advance.LongestStepWithin(0.234), 0.5);
  EXPECT_DOUBLE_EQ(advance.LongestStepWithin(-0.1), 0.1);  // never less than the first row
  EXPECT_NEAR(ThesisTurnTable().AmountFor(0.1), 8.41 * M_PI / 180, 1e-12);  // Table 3.3
  for (double seconds : {0.05, 0.1, 0.37, 0.55, 1.0, 1.3}) {
    EXPECT_NEAR(advance.SecondsFor(advance.AmountFor(seconds)), seconds, 1e-12) << seconds;
  }
  EXPECT_EQ(advance.SecondsFor(-0.01), 0.0);
}

TEST(MotionTable, RejectsTablesThatDoNotIncrease) {
  std::string why;
  EXPECT_FALSE(MotionTable{}.IsValid(&why));
  EXPECT_FALSE((MotionTable{{{0.1, 0.05}, {0.2, 0.04}}}).IsValid(&why));
  EXPECT_NE(why.find("row 2"), std::string::npos);
  EXPECT_FALSE((MotionTable{{{0.0, 0.05}}}).IsValid(&why));
}

}  // namespace
}  // namespace otslam::explore
