#include "sim/motion_experiment.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "sim/random_streams.h"
#include "sim/sim_robot.h"
#include "sim/square_room.h"

namespace otslam::sim {

std::vector<motion::MotionMeasure> SimulateMotionRuns(const RobotModel& model,
                                                      motion::MotionKind kind, double t_s,
                                                      const MotionExperimentOptions& options) {
  SimOptions sim;
  sim.seed = options.seed;
  sim.battery_level = options.battery_level;
  sim.trajectory_period_s = 1e3;  // events only: nobody reads the samples here
  SimRobot robot(MakeSquareRoom({-3, -3}, {3, 3}), model, sim);
  std::vector<motion::MotionMeasure> runs;
  for (int i = 0; i < options.runs; ++i) {
    robot.PlaceRobot({});
    const geometry::Pose2 before = robot.ground_truth().pose;
    (void)robot.drive().Run(motion::PrimitiveOf(kind), hal::Seconds(t_s));
    (void)robot.clock().WaitFor(hal::Seconds(options.settle_s));
    runs.push_back(motion::MeasureFromPoses(kind, before, robot.ground_truth().pose,
                                            model.back_marker.position_m));
  }
  return runs;
}

motion::MotionMeasure SimulateRun(const RobotModel& model, motion::MotionKind kind, double t_s,
                                  const RunDeviation& deviation, double settle_s) {
  SimOptions sim;
  sim.trajectory_period_s = 1e3;
  SimRobot robot(MakeSquareRoom({-3, -3}, {3, 3}), model, sim);
  const SideDirections dir = DirectionsOf(motion::PrimitiveOf(kind));
  const double duty = model.drive.primitive_duty;
  (void)robot.drive().SetWheelDuty(dir.left * duty * deviation.left_factor,
                                   dir.right * duty * deviation.right_factor);
  (void)robot.clock().WaitFor(hal::Seconds(std::max(0.0, t_s + deviation.duration_offset_s)));
  (void)robot.drive().Stop();
  (void)robot.clock().WaitFor(hal::Seconds(settle_s));
  return motion::MeasureFromPoses(kind, {}, robot.ground_truth().pose,
                                  model.back_marker.position_m);
}

std::uint64_t RowSeed(std::uint64_t seed, motion::MotionKind kind, size_t row) {
  return RandomStream(seed, std::string("motion-table/") + motion::MotionKindName(kind) + "/" +
                                std::to_string(row))();
}

std::vector<motion::MotionRow> SimulateMotionTable(const RobotModel& model,
                                                   const motion::MotionTable& measured,
                                                   const MotionExperimentOptions& options) {
  std::vector<motion::MotionRow> rows;
  for (size_t i = 0; i < measured.rows.size(); ++i) {
    MotionExperimentOptions row_options = options;
    row_options.seed = RowSeed(options.seed, measured.kind, i);
    const double t = measured.rows[i].t_s;
    rows.push_back(motion::Summarize(t, SimulateMotionRuns(model, measured.kind, t, row_options)));
  }
  return rows;
}

}  // namespace otslam::sim
