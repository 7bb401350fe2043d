// Following a route with the thesis's timed primitives (section 4.2.1, Algorithm 1): at every
// stop the robot photographs, re-localises in the map, and decides one motion. When the next
// waypoint's bearing is off, it turns in place for the time the turn table gives for that angle;
// otherwise it advances, either a constant step or the variable advance of Algorithm 1: the
// longest step of the advance table (Table 3.5) that does not go beyond the remaining distance,
// arriving when within 10 cm. The tables say what a primitive does on average; what it did is
// measured at the next stop, and the ratio of measured to tabulated (a gain per table, a
// running mean) corrects the next choice, because the battery and the floor shift the tables
// (digest section 4). A leg that is no longer safe on the grid (after a map change or a drift)
// is replanned from where the robot stands.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/explore/motion_table.h"
#include "core/navigate/look_around.h"
#include "core/navigate/occupancy_grid.h"
#include "core/navigate/planner.h"

namespace otslam::navigate {

enum class AdvanceMode { kConstant, kVariable };
const char* AdvanceModeName(AdvanceMode mode);

struct FollowOptions {
  AdvanceMode advance = AdvanceMode::kVariable;
  // Constant advance: one step of this duration every time (ours: 0.2 s, 7.75 cm in Table 3.5,
  // under the 20 cm that would let it jump over the arrival circle).
  double constant_advance_s = 0.2;
  double arrive_m = 0.10;  // Algorithm 1: closer than 10 cm to the waypoint is there
  // ... truly: the robot judges only its estimate, so it arrives when the estimate is within
  // arrive_m - estimate_error_m, room for what the estimate may be off by (ours: 3 cm, above
  // the 95th percentile of the error at every stop of 20 seeds, bench/navigate_sweep).
  double estimate_error_m = 0.03;
  double ArrivalRadius() const { return arrive_m - estimate_error_m; }
  // Turn before advancing when the waypoint's bearing is off by more than this.
  double heading_tolerance_rad = 6.0 * M_PI / 180.0;
  double min_turn_s = 0.04;  // shorter turns barely move the wheels
  bool adapt_gains = true;   // correct the tables by what the last motions measured
  // Re-localising at a stop: the photos (straight ahead first, then outwards until one decides)
  // matched against the map among the poses near the one the tables predict: within
  // track_drift_m plus track_drift_fraction of the advance, track_turn_drift plus
  // track_drift_fraction of the turn. A pose farther away that fits a few wall markers as well
  // (they all share ID 1) is not believed; two answers within the gate are ambiguous and more
  // photos are taken. Nothing sure after every pan: a full LookAndRelocalise.
  double track_drift_m = 0.06;
  double track_turn_drift_rad = 10.0 * M_PI / 180.0;
  double track_drift_fraction = 0.3;
  int track_min_matched = 2;
  // A pose decided on fewer markers than this takes the next pan too (the sure answer with the
  // most markers is kept): two wall markers fix it only to a few centimetres.
  int track_sure_matched = 3;
  int max_steps = 150;  // motions (turns and advances) per route
  PlanOptions plan;
  LookOptions look = DefaultLookOptions();  // also the motion tables (look.tables)
  bool IsValid(std::string* error) const;
};

// One motion and what the stop after it found.
struct FollowStep {
  int number = 0;  // 1, 2, ...
  hal::Motion motion = hal::Motion::kStop;
  double seconds = 0.0;
  int waypoint = 0;           // index of the waypoint it was heading for
  geometry::Pose2 predicted;  // by the tables (and gains) from the pose before
  geometry::Pose2 estimate;   // re-localised at the stop after it
  int matched = 0;            // markers the re-localisation matched
  int photos = 0;             // photos it took
  double robot_time_s = 0.0;  // the robot clock at the stop
};

// What a stop tells an observer (change detection): the pose and every sighting.
struct StopView {
  geometry::Pose2 pose;
  std::vector<SeenMarker> sightings;
  std::vector<double> pans_rad;
};

// The robot believed itself at a waypoint (within ArrivalRadius()) after `steps` motions.
struct Arrival {
  Eigen::Vector2d waypoint = Eigen::Vector2d::Zero();  // map frame
  int steps = 0;                                       // 0: at the start already
};

struct FollowResult {
  bool reached = false;  // the last waypoint within ArrivalRadius() (estimated)
  std::string why;       // how it ended
  int advances = 0, turns = 0, photos = 0, replans = 0, full_relocalisations = 0;
  double robot_seconds = 0.0;  // clock spent on the route
  std::vector<FollowStep> steps;
  std::vector<Arrival> arrivals;                     // in order, one per waypoint reached
  std::vector<geometry::Pose2> trajectory;           // estimated, at every stop
  std::vector<std::vector<Eigen::Vector2d>> routes;  // the waypoints, first and after replans
  std::vector<std::vector<Eigen::Vector2d>> paths;   // the planned paths (when planned)
  geometry::Pose2 final_pose;
  double turn_gain = 1.0, advance_gain = 1.0;  // as last adapted
};

class RouteFollower {
 public:
  // Returns true when it changed the map (and `map` and `grid` with it): the route is replanned.
  using StopObserver = std::function<bool(const StopView& stop)>;

  // `grid` may be null: a hand-given route is then followed as given, never replanned.
  // The map and grid are read again after an observer reports a change. Precondition:
  // options.IsValid().
  RouteFollower(hal::Robot& robot, Detector detect, const MapView& map, const OccupancyGrid* grid,
                FollowOptions options);
  void SetStopObserver(StopObserver observer) { observer_ = std::move(observer); }

  // From `start` (a pose relocalisation found) through `waypoints` in order. With a grid and
  // `goal` the route is planned (and replanned) to the goal; `waypoints` is then ignored.
  FollowResult Follow(const geometry::Pose2& start, std::vector<Eigen::Vector2d> waypoints,
                      std::optional<Eigen::Vector2d> goal);

 private:
  bool Move(hal::Motion motion, double seconds, FollowResult& result);
  // Re-localises after a motion; false when the robot is lost or the HAL failed.
  bool Relocalise(const PoseGate& gate, FollowStep& step, FollowResult& result, StopView& stop);
  bool Replan(const geometry::Pose2& from, const Eigen::Vector2d& goal, FollowResult& result,
              std::vector<Eigen::Vector2d>& waypoints);

  hal::Robot& robot_;
  Detector detect_;
  const MapView& map_;
  const OccupancyGrid* grid_;
  FollowOptions options_;
  StopObserver observer_;
  double turn_gain_ = 1.0, advance_gain_ = 1.0;
  int gain_samples_turn_ = 0, gain_samples_advance_ = 0;
};

}  // namespace otslam::navigate
