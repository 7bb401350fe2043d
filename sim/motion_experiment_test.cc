// The simulated robot against the thesis's tables (the bar, the battery's shift) and the
// optimiser that fits the model to them.
#include "sim/motion_experiment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/nelder_mead.h"

namespace otslam::sim {
namespace {

RobotModel DefaultModel() { return LoadRobotModel(OTSLAM_SOURCE_DIR "/robots/k0073.yaml"); }

// The bar on the default (fitted) robot model: every row of Tables 3.3, 3.4 and 3.5,
// simulated on ground truth with 100 runs per row and a seed the fit did not see. The model does
// not meet it on every row (README, "What works today"; docs/motion-model.md says why): this
// test prints each row that misses and holds the model to the rows it meets, so a change that
// loses rows fails here. It meets 25 of 30 at this seed (22-26 over seeds 1, 1000, 2000 and
// 3000); the guard leaves one row of slack for the last bits that differ between the debug,
// release and sanitizer builds.
constexpr int kRowsMeetingTheBar = 24;

TEST(MotionTables, DefaultModelAgainstTheBar) {
  const RobotModel model = DefaultModel();
  MotionExperimentOptions options;
  options.runs = 100;
  options.seed = 1000;
  int met = 0;
  for (motion::MotionKind kind : motion::kMotionKinds) {
    const auto& table = motion::ThesisMotionTables()[static_cast<int>(kind)];
    const auto simulated = SimulateMotionTable(model, table, options);
    const auto& measured = table.rows;
    ASSERT_EQ(simulated.size(), measured.size());
    for (size_t i = 0; i < measured.size(); ++i) {
      const motion::BarVerdict v = motion::CheckBar(kind, measured[i], simulated[i]);
      met += v.ok() ? 1 : 0;
      if (v.ok()) continue;
      const motion::BarQuantity m = motion::BarQuantityOf(kind, measured[i]);
      const motion::BarQuantity s = motion::BarQuantityOf(kind, simulated[i]);
      std::printf("beyond the bar: %s %.1f s: mean %.2f vs %.2f +- %.2f, sd %.2f vs %.2f\n",
                  motion::MotionKindName(kind), measured[i].t_s, s.mean, m.mean, v.mean_tolerance,
                  s.sd, m.sd);
    }
  }
  std::printf("%d of 30 rows meet the bar\n", met);
  EXPECT_GE(met, kRowsMeetingTheBar);
}

// Thesis section 3.6: at full charge a 0.5 s turn goes as far as the 0.6 s row, nearly flat as
// the 0.4 s row.
TEST(MotionTables, BatteryLevelShiftsTheTurnRows) {
  const RobotModel model = DefaultModel();
  const auto& turn = motion::ThesisMotionTables()[static_cast<int>(motion::MotionKind::kTurn)].rows;
  MotionExperimentOptions options;
  options.runs = 20;
  options.battery_level = 1.0;
  const motion::MotionRow full =
      motion::Summarize(0.5, SimulateMotionRuns(model, motion::MotionKind::kTurn, 0.5, options));
  EXPECT_NEAR(full.deg_mean, turn[5].deg_mean, turn[5].deg_sd);
  options.battery_level = model.battery.low_level;
  const motion::MotionRow low =
      motion::Summarize(0.5, SimulateMotionRuns(model, motion::MotionKind::kTurn, 0.5, options));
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
