#include "sim/motion_tables.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/io/input_error.h"
#include "sim/motion_experiment.h"
#include "sim/nelder_mead.h"

namespace otslam::sim {
namespace {

using ::testing::HasSubstr;

RobotModel DefaultModel() { return LoadRobotModel(OTSLAM_SOURCE_DIR "/robots/k0073.yaml"); }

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
  const MotionMeasure m = MeasureFromPoses(MotionKind::kTurn, {1, 1, M_PI / 2}, {1, 1, M_PI},
                                           Eigen::Vector2d(-0.05, 0.0));
  EXPECT_NEAR(m.deg, 90.0, 1e-9);
  EXPECT_NEAR(m.cm, 5.0, 1e-9);
  const MotionMeasure s =
      MeasureFromPoses(MotionKind::kStraight, {0, 0, 0}, {0.3, 0.4, 0.1}, Eigen::Vector2d::Zero());
  EXPECT_NEAR(s.cm, 50.0, 1e-9);
}

// The bar on the default (fitted) robot model: every row of Tables 3.3, 3.4 and 3.5,
// simulated on ground truth with 20 runs per row and a seed the fit did not see. The model does
// not meet it on every row yet (README, "What works today"): this test prints each row that
// misses and holds the fitted model to the number of rows it met when it was fitted, so a
// change that loses rows fails here. The fit met 15 of 30 with the fit's check seed and 16 with
// this one; the guard leaves one row of slack for the last bits that differ between the
// debug, release and sanitizer builds.
constexpr int kRowsMeetingTheBar = 15;

TEST(MotionTables, DefaultModelAgainstTheBar) {
  const RobotModel model = DefaultModel();
  MotionExperimentOptions options;
  options.runs = 20;
  options.seed = 1000;
  int met = 0;
  for (MotionKind kind : kMotionKinds) {
    const auto simulated = SimulateMotionTable(model, kind, options);
    const auto& measured = ThesisMotionTables()[static_cast<int>(kind)].rows;
    ASSERT_EQ(simulated.size(), measured.size());
    for (size_t i = 0; i < measured.size(); ++i) {
      const BarVerdict v = CheckBar(kind, measured[i], simulated[i]);
      met += v.ok() ? 1 : 0;
      if (v.ok()) continue;
      const BarQuantity m = BarQuantityOf(kind, measured[i]);
      const BarQuantity s = BarQuantityOf(kind, simulated[i]);
      std::printf("beyond the bar: %s %.1f s: mean %.2f vs %.2f +- %.2f, sd %.2f vs %.2f\n",
                  MotionKindName(kind), measured[i].t_s, s.mean, m.mean, v.mean_tolerance, s.sd,
                  m.sd);
    }
  }
  std::printf("%d of 30 rows meet the bar\n", met);
  EXPECT_GE(met, kRowsMeetingTheBar);
}

// Thesis section 3.6: at full charge a 0.5 s turn goes as far as the 0.6 s row, nearly flat as
// the 0.4 s row.
TEST(MotionTables, BatteryLevelShiftsTheTurnRows) {
  const RobotModel model = DefaultModel();
  const auto& turn = ThesisMotionTables()[static_cast<int>(MotionKind::kTurn)].rows;
  MotionExperimentOptions options;
  options.runs = 20;
  options.battery_level = 1.0;
  const MotionRow full = Summarize(0.5, SimulateMotionRuns(model, MotionKind::kTurn, 0.5, options));
  EXPECT_NEAR(full.deg_mean, turn[5].deg_mean, turn[5].deg_sd);
  options.battery_level = model.battery.low_level;
  const MotionRow low = Summarize(0.5, SimulateMotionRuns(model, MotionKind::kTurn, 0.5, options));
  EXPECT_NEAR(low.deg_mean, turn[3].deg_mean, turn[3].deg_sd);
}

TEST(NelderMead, FindsTheRosenbrockMinimum) {
  auto rosenbrock = [](const std::vector<double>& x) {
    return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2);
  };
  NelderMeadOptions options;
  options.max_evaluations = 2000;
  options.tolerance = 1e-14;
  const NelderMeadResult r = MinimizeNelderMead(rosenbrock, {-1.2, 1.0}, options);
  EXPECT_NEAR(r.x[0], 1.0, 1e-3);
  EXPECT_NEAR(r.x[1], 1.0, 2e-3);
  EXPECT_LE(r.evaluations, 2000 + 3);
}

}  // namespace
}  // namespace otslam::sim
