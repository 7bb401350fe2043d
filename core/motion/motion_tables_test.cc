// The thesis's tables as the program holds them, their parser's messages, the bar and the
// arithmetic of one run.
#include "core/motion/motion_tables.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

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

// A robot's own tables, as `otslam characterize --out` writes them, read back.
class OwnTables : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::create_directories(dir_);
    const std::vector<MotionRow> rows = {{0.1, 8.0, 1.5, 0.2, 0.1, true},
                                         {0.2, 21.0, 1.25, 0.5, 0.2, true}};
    for (const char* name : {"turn", "arc", "straight"}) Write(name, RowsToCsv(rows));
  }
  void Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / (name + ".csv")) << text;
  }
  std::filesystem::path dir_;
};

TEST_F(OwnTables, ReadBackWhatCharacterizeWrites) {
  const auto tables = LoadMotionTables(dir_);
  const MotionTable& arc = tables[static_cast<int>(MotionKind::kArc)];
  EXPECT_EQ(arc.kind, MotionKind::kArc);
  ASSERT_EQ(arc.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(arc.rows[1].t_s, 0.2);
  EXPECT_DOUBLE_EQ(arc.rows[1].deg_mean, 21.0);
  EXPECT_DOUBLE_EQ(arc.rows[1].deg_sd, 1.25);
  // A spreadsheet's line ends read the same.
  Write("turn", "t_s,deg_mean,deg_sd,cm_mean,cm_sd\r\n0.1,8,1.5,0.2,0.1\r\n");
  EXPECT_DOUBLE_EQ(LoadMotionTables(dir_)[0].rows.at(0).cm_sd, 0.1);
  // The rows are matched by duration: one reproduced row meets the bar, the other has no
  // measured row to be held against.
  const BarCount count =
      CountBar(MotionKind::kArc, arc, {{0.1, 9.0, 1.0, 0, 0, true}, {0.3, 30.0, 1.0, 0, 0, true}});
  EXPECT_EQ(count.met, 1);
  EXPECT_EQ(count.compared, 1);
}

TEST_F(OwnTables, BadFilesAreNamedWithTheirLine) {
  auto message = [&] {
    try {
      LoadMotionTables(dir_);
    } catch (const io::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Write("arc", "t_s,deg_mean,deg_sd,cm_mean,cm_sd\n0.2,1,1,1,1\n0.1,1,1,1,1\n");
  EXPECT_THAT(message(), HasSubstr("arc.csv:3"));
  EXPECT_THAT(message(), HasSubstr("increasing order"));
  Write("arc", "t_s,deg_mean,deg_sd,cm_mean,cm_sd\n0.1,1,-1,1,1\n");
  EXPECT_THAT(message(), HasSubstr("standard deviations >= 0"));
  Write("arc", "t_s,deg_mean,deg_sd,cm_mean,cm_sd\n0.1,5,0,1,1\n");
  EXPECT_THAT(message(), HasSubstr("expected a deg_sd > 0"));
  Write("arc", "t_s,deg_mean,deg_sd,cm_mean,cm_sd\n0.1,,,1,1\n");
  EXPECT_THAT(message(), HasSubstr("expected the degree columns"));
  Write("arc", "t,deg\n");
  EXPECT_THAT(message(), HasSubstr("arc.csv:1"));
  std::filesystem::remove(dir_ / "straight.csv");
  Write("arc", RowsToCsv({{0.1, 8.0, 1.5, 0.2, 0.1, true}}));
  EXPECT_THAT(message(), HasSubstr("straight.csv: cannot be read"));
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
