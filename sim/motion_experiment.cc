#include "sim/motion_experiment.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/sim_robot.h"
#include "sim/square_room.h"

namespace otslam::sim {

double TurnDegrees(MotionKind kind, double yaw_change_rad) {
  double deg = geometry::WrapAngle(yaw_change_rad) * 180.0 / std::numbers::pi;
  if (kind != MotionKind::kStraight && deg < -90.0) deg += 360.0;
  return deg;
}

MotionMeasure MeasureFromPoses(MotionKind kind, const geometry::Pose2& before,
                               const geometry::Pose2& after, const Eigen::Vector2d& marker_in_b) {
  MotionMeasure m;
  m.deg = TurnDegrees(kind, after.yaw - before.yaw);
  if (kind == MotionKind::kStraight) {
    m.cm = 100.0 * std::hypot(after.x - before.x, after.y - before.y);
  } else {
    const Eigen::Vector2d moved = after * marker_in_b - before * marker_in_b;
    m.cm = 100.0 * moved.dot(Eigen::Vector2d(std::cos(before.yaw), std::sin(before.yaw)));
  }
  return m;
}

MotionRow Summarize(double t_s, const std::vector<MotionMeasure>& runs) {
  MotionRow row;
  row.t_s = t_s;
  const double n = static_cast<double>(runs.size());
  for (const MotionMeasure& m : runs) {
    row.deg_mean += m.deg / n;
    row.cm_mean += m.cm / n;
  }
  if (runs.size() > 1) {
    for (const MotionMeasure& m : runs) {
      row.deg_sd += (m.deg - row.deg_mean) * (m.deg - row.deg_mean) / (n - 1);
      row.cm_sd += (m.cm - row.cm_mean) * (m.cm - row.cm_mean) / (n - 1);
    }
  }
  row.deg_sd = std::sqrt(row.deg_sd);
  row.cm_sd = std::sqrt(row.cm_sd);
  return row;
}

std::vector<MotionMeasure> SimulateMotionRuns(const RobotModel& model, MotionKind kind, double t_s,
                                              const MotionExperimentOptions& options) {
  SimOptions sim;
  sim.seed = options.seed;
  sim.battery_level = options.battery_level;
  sim.trajectory_period_s = 1e3;  // events only: nobody reads the samples here
  SimRobot robot(MakeSquareRoom({-3, -3}, {3, 3}), model, sim);
  std::vector<MotionMeasure> runs;
  for (int i = 0; i < options.runs; ++i) {
    robot.PlaceRobot({});
    const geometry::Pose2 before = robot.ground_truth().pose;
    (void)robot.drive().Run(PrimitiveOf(kind), hal::Seconds(t_s));
    (void)robot.clock().WaitFor(hal::Seconds(options.settle_s));
    runs.push_back(
        MeasureFromPoses(kind, before, robot.ground_truth().pose, model.back_marker.position_m));
  }
  return runs;
}

MotionMeasure SimulateRun(const RobotModel& model, MotionKind kind, double t_s,
                          const RunDeviation& deviation, double settle_s) {
  SimOptions sim;
  sim.trajectory_period_s = 1e3;
  SimRobot robot(MakeSquareRoom({-3, -3}, {3, 3}), model, sim);
  const SideDirections dir = DirectionsOf(PrimitiveOf(kind));
  const double duty = model.drive.primitive_duty;
  (void)robot.drive().SetWheelDuty(dir.left * duty * deviation.left_factor,
                                   dir.right * duty * deviation.right_factor);
  (void)robot.clock().WaitFor(hal::Seconds(std::max(0.0, t_s + deviation.duration_offset_s)));
  (void)robot.drive().Stop();
  (void)robot.clock().WaitFor(hal::Seconds(settle_s));
  return MeasureFromPoses(kind, {}, robot.ground_truth().pose, model.back_marker.position_m);
}

std::vector<MotionRow> SimulateMotionTable(const RobotModel& model, MotionKind kind,
                                           const MotionExperimentOptions& options) {
  std::vector<MotionRow> rows;
  const MotionTable& measured = ThesisMotionTables()[static_cast<int>(kind)];
  for (size_t i = 0; i < measured.rows.size(); ++i) {
    MotionExperimentOptions row_options = options;
    row_options.seed = options.seed + i;
    const double t = measured.rows[i].t_s;
    rows.push_back(Summarize(t, SimulateMotionRuns(model, kind, t, row_options)));
  }
  return rows;
}

}  // namespace otslam::sim
