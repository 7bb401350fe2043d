// The thesis's tables as the program holds them, their parser's messages, the bar and the
// arithmetic of one run.
#include "core/motion/motion_tables.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/io/input_error.h"
#include "core/motion/motion_measure.h"

namespace otslam::motion {
namespace {

using ::testing::HasSubstr;

TEST(MotionTables, HoldTheThesisRows) {
  const auto& tables = ThesisMotionTables();
  for (const MotionTable& table : tables) ASSERT_EQ(table.rows.size(), 10u);
  const MotionRow& turn = tables[static_cast<int>(MotionKind::kTurn)].rows[5];
  EXPECT_DOUBLE_EQ(turn.t_s, 0.6);
  EXPECT_DOUBLE_EQ(turn.deg_mean, 90.19);
  EXPECT_DOUBLE_EQ(turn.cm_mean, 19.36);
  const MotionRow& straight = tables[static_cast<int>(MotionKind::kStraight)].rows[9];
  EXPECT_FALSE(straight.has_deg);
  EXPECT_DOUBLE_EQ(straight.cm_mean, 49.9);
  EXPECT_DOUBLE_EQ(tables[static_cast<int>(MotionKind::kArc)].rows[0].deg_sd, 0.95);
}

TEST(MotionTables, BadCsvIsNamedWithItsLine) {
  try {
    ParseMotionTablesCsv("# c\ntable,t_s,deg_mean,deg_sd,cm_mean,cm_sd\nturn,0.1,x,1,2,3\n",
                         "t.csv");
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("t.csv:3"));
    EXPECT_THAT(e.what(), HasSubstr("expected a number, got 'x'"));
  }
  EXPECT_THROW(
      ParseMotionTablesCsv("table,t_s,deg_mean,deg_sd,cm_mean,cm_sd\nspin,0.1,1,1,2,3\n", "t.csv"),
      io::InputError);
}

TEST(MotionTables, TheBarUsesTheLargerOfSdAndTheFloor) {
  const MotionRow measured{0.5, 46.19, 2.02, 10.89, 0.75, true};
  MotionRow simulated{0.5, 48.0, 1.5, 0.0, 0.0, true};
  EXPECT_TRUE(CheckBar(MotionKind::kArc, measured, simulated).ok());
  simulated.deg_mean = 48.3;  // 2.11 off: beyond sd 2.02 and beyond 2 degrees
  EXPECT_FALSE(CheckBar(MotionKind::kArc, measured, simulated).mean_ok);
  simulated.deg_mean = 46.0;
  simulated.deg_sd = 0.9;  // below half the measured sd
  EXPECT_FALSE(CheckBar(MotionKind::kArc, measured, simulated).sd_ok);
  const MotionRow straight{0.2, 0, 0, 7.75, 0.48, false};
  EXPECT_TRUE(CheckBar(MotionKind::kStraight, straight, {0.2, 0, 0, 8.7, 0.5, true}).mean_ok);
  EXPECT_FALSE(CheckBar(MotionKind::kStraight, straight, {0.2, 0, 0, 8.8, 0.5, true}).mean_ok);
}

TEST(MotionExperiment, MeasuresTheMarkerAlongTheStartHeading) {
  // A quarter turn left about the centre moves a marker 5 cm behind the centre 5 cm forward.
  const MotionMeasure m = MeasureFromPoses(MotionKind::kTurn, {1, 1, std::numbers::pi / 2},
                                           {1, 1, std::numbers::pi}, Eigen::Vector2d(-0.05, 0.0));
  EXPECT_NEAR(m.deg, 90.0, 1e-9);
  EXPECT_NEAR(m.cm, 5.0, 1e-9);
  const MotionMeasure s =
      MeasureFromPoses(MotionKind::kStraight, {0, 0, 0}, {0.3, 0.4, 0.1}, Eigen::Vector2d::Zero());
  EXPECT_NEAR(s.cm, 50.0, 1e-9);
}

}  // namespace
}  // namespace otslam::motion
