// The thesis's motion characterisation measured on the simulator's ground truth: put the robot
// down, run one timed primitive, let it settle, and compare the poses before and after. Fast
// (no rendering), this is what `otslam fit-motion` and the tables-bar test use; `otslam
// characterize` repeats the same experiment with a camera and the marker detector instead.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/motion/motion_measure.h"
#include "core/motion/motion_tables.h"
#include "sim/robot_model.h"

namespace otslam::sim {

struct MotionExperimentOptions {
  int runs = 10;                // per duration, as in the thesis
  std::uint64_t seed = 1;       // SimulateMotionTable: each row its own robot, seeded RowSeed
  double battery_level = -1.0;  // < 0: the model's nominal level
  double settle_s = 0.5;        // wait after the primitive before measuring
};

// Runs of `kind` for `t_s` on a fresh simulated robot on an open floor (one robot for all the
// runs, put back between them as the thesis did by hand).
std::vector<motion::MotionMeasure> SimulateMotionRuns(const RobotModel& model,
                                                      motion::MotionKind kind, double t_s,
                                                      const MotionExperimentOptions& options);
// One run without the model's random variation but with a chosen deviation from it: the motors
// run for t_s + duration_offset_s with each side's speed scaled (what a variation draw does).
struct RunDeviation {
  double duration_offset_s = 0.0;
  double left_factor = 1.0;
  double right_factor = 1.0;
};
motion::MotionMeasure SimulateRun(const RobotModel& model, motion::MotionKind kind, double t_s,
                                  const RunDeviation& deviation, double settle_s = 0.5);

// The seed of row `row`'s robot in a table of `kind`: drawn from the stream
// "motion-table/<kind>/<row>" of `seed` (sim/random_streams.h), so that the rows of one table,
// the three tables and the tables of neighbouring seeds all draw apart, as separate runs of a real
// experiment do.
std::uint64_t RowSeed(std::uint64_t seed, motion::MotionKind kind, size_t row);

// The whole table of `measured`'s kind at its durations, each row on its own robot (RowSeed).
std::vector<motion::MotionRow> SimulateMotionTable(const RobotModel& model,
                                                   const motion::MotionTable& measured,
                                                   const MotionExperimentOptions& options);

}  // namespace otslam::sim
