// The fit on tables a robot of known physics produced: what `otslam fit-motion --tables` does
// for a user's robot, and the evidence that the fit can meet the bar when the tables come from
// one physical robot (the thesis's do not: docs/motion-model.md).
#include "sim/motion_fit.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>

#include "sim/motion_experiment.h"

namespace otslam::sim {
namespace {

RobotModel DefaultModel() { return LoadRobotModel(OTSLAM_SOURCE_DIR "/robots/k0073.yaml"); }

// Another K0073: heavier to turn, faster and weaker motors, stickier gears, less grip; its
// tables meet the bar against the thesis's on 1 of 30 rows.
RobotModel AnotherRobot() {
  RobotModel m = DefaultModel();
  m.chassis.yaw_inertia_kgm2 = 0.026;
  m.motor.no_load_speed_mps = 1.8;
  m.motor.stall_force_n = 4.2;
  m.motor.gear_friction_n = 0.9;
  m.motor.release_brake = 0.2;
  m.friction.lateral = 0.33;
  m.friction.longitudinal = 2.0;
  return m;
}

std::array<motion::MotionTable, 3> Tables(const RobotModel& model, int runs, std::uint64_t seed) {
  std::array<motion::MotionTable, 3> tables;
  for (const motion::MotionTable& thesis : motion::ThesisMotionTables()) {
    MotionExperimentOptions options;
    options.runs = runs;
    options.seed = seed;
    tables[static_cast<int>(thesis.kind)] = {thesis.kind,
                                             SimulateMotionTable(model, thesis, options)};
  }
  return tables;
}

TEST(FitMotion, MeetsTheBarOnTheTablesOfAnotherRobot) {
  const RobotModel start = DefaultModel();
  MotionFitOptions options;
  options.tables = Tables(AnotherRobot(), 10, 11);  // ten runs a row, as the thesis measured
  options.fit_battery = false;
  MotionFitReport report;
  const RobotModel fitted = FitMotionModel(start, options, &report);
  std::printf("%s", report.log.c_str());
  // The thesis's tables leave the means' cost at 100 after 1000 evaluations; these reach a few.
  EXPECT_LT(report.mean_cost_after, 5.0);
  EXPECT_EQ(fitted.battery.nominal_level, start.battery.nominal_level);

  // Held against the same tables with draws the fit did not see: the fitted model meets about
  // as many rows as the robot that made them (ten runs a row scatter; a correct model does not
  // always meet all 30, bench/tables_consistency.sh).
  auto rows_met = [&](const RobotModel& model) {
    const auto check = Tables(model, 100, 1000);
    int met = 0;
    for (const motion::MotionTable& measured : options.tables) {
      met += motion::CountBar(measured.kind, measured, check[static_cast<int>(measured.kind)].rows)
                 .met;
    }
    return met;
  };
  const int fitted_rows = rows_met(fitted), true_rows = rows_met(AnotherRobot());
  std::printf("rows meeting the bar: fitted model %d of 30, the robot itself %d\n", fitted_rows,
              true_rows);
  EXPECT_GE(fitted_rows, true_rows - 1);
  // 30 in the release build (the default model on the thesis's tables: 22-26); one row of slack
  // for the last bits that differ between the debug, release and sanitizer builds, as in
  // MotionTables.DefaultModelAgainstTheBar.
  EXPECT_GE(fitted_rows, 29);
}

}  // namespace
}  // namespace otslam::sim
