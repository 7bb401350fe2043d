#include "sim/overhead_rig.h"

namespace otslam::sim {
namespace {

motion::MotionMeasure TrueMotion(const TrueRunLog& log, const SimRobot& robot) {
  return motion::MeasureFromPoses(log.kind, log.start, robot.ground_truth().pose,
                                  robot.model().back_marker.position_m);
}

}  // namespace

hal::Result<SimOverheadRig> OpenSimOverheadRig(SimRobot& robot, const SimOverheadOptions& options,
                                               const markers::DetectorOptions& detector) {
  SimOverheadRig out;
  out.camera = std::make_unique<FixedCamera>(robot, options.T_world_camera, options.model,
                                             options.photo_time_s);
  out.rig.robot = &robot;
  out.rig.overhead = {out.camera.get(), options.model};
  auto floor = motion::MeasureFloor(out.rig.overhead, options.floor, detector);
  if (!floor.ok()) return floor.status();
  out.floor = *floor;
  out.rig.T_camera_floor = floor->T_camera_floor;
  const double straight_start_m = options.straight_start_m;
  out.rig.reposition = [&robot, straight_start_m, log = out.truth](motion::MotionKind kind) {
    if (log->running) log->runs.push_back(TrueMotion(*log, robot));
    robot.PlaceRobot({kind == motion::MotionKind::kStraight ? straight_start_m : 0.0, 0.0, 0.0});
    log->kind = kind;
    log->start = robot.ground_truth().pose;
    log->battery_levels.push_back(robot.ground_truth().battery_level);
    log->running = true;
    return hal::Status::Ok();
  };
  return out;
}

std::array<std::vector<motion::MotionRow>, 3> TrueTablesOfTheRuns(
    const SimOverheadRig& rig, const SimRobot& robot,
    const motion::CharacterizationOptions& options, int runs_without_marker) {
  std::vector<motion::MotionMeasure> runs = rig.truth->runs;
  if (rig.truth->running) runs.push_back(TrueMotion(*rig.truth, robot));
  std::array<std::vector<motion::MotionRow>, 3> tables;
  const size_t per_row = static_cast<size_t>(options.runs);
  if (runs_without_marker != 0 || runs.size() != 3 * options.durations_s.size() * per_row) {
    return tables;
  }
  auto next = runs.begin();
  for (motion::MotionKind kind : motion::kMotionKinds) {
    for (double t : options.durations_s) {
      tables[static_cast<int>(kind)].push_back(
          motion::Summarize(t, std::vector<motion::MotionMeasure>(next, next + per_row)));
      next += per_row;
    }
  }
  return tables;
}

}  // namespace otslam::sim
