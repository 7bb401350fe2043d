// Relocalisation on the robot: photographs from where it stands until the constellation of
// markers seen decides the pose. First one photo straight ahead; when that is not decisive, the
// camera pan sweep the thesis proposes (section 5.1: -90 ... 90 degrees in 30-degree steps);
// when that is still ambiguous (the thesis arena is symmetric under a half turn except for its
// box markers), a half turn in place and another sweep, which sees the rest of the room. A
// turn in place keeps the robot inside the disc the planner keeps clear, so it is safe before
// the pose is known. Still ambiguous, the robot moves only along a line that is safe from every
// place it may be at, and looks again; nothing else moves it until an answer is sure.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/explore/motion_table.h"
#include "core/navigate/occupancy_grid.h"
#include "core/navigate/relocalise.h"
#include "hal/robot.h"

namespace otslam::navigate {

using Detector = std::function<std::vector<markers::MarkerDetection>(const cv::Mat& image)>;

// What the timed primitives do, on average: the thesis's tables by default; the robot's own
// measured tables in a mission config (scenarios/navigate-sim.yaml).
struct MotionTables {
  explore::MotionTable advance = explore::ThesisAdvanceTable();  // Table 3.5, metres
  explore::MotionTable turn = explore::ThesisTurnTable();        // Table 3.3, radians
};

struct LookOptions {
  std::vector<double> sweep_pans_rad;  // default: -90 ... 90 degrees in 30-degree steps
  // One photo straight ahead decides alone when it is localised on at least this many markers
  // and explains all it saw.
  int sure_matched = 3;
  // Half turns in place when a sweep stays ambiguous, each two left turns of the duration the
  // turn table gives for 90 degrees.
  int max_half_turns = 1;
  // How far a half turn in place may shift the robot (the answer after the turn must lie this
  // close to one of the candidates before it).
  double turn_drift_m = 0.15;
  // Still ambiguous after the half turns: up to `max_moves` moves along the heading that is
  // safe (on the grid, inflated by the robot's radius) from every place still possible, of at
  // least `min_move_m` and at most `max_move_m`, then another sweep; its answer must lie within
  // `move_drift_m` of where one of those places would have taken the robot.
  int max_moves = 3;
  double min_move_m = 0.12;
  double max_move_m = 0.50;
  double move_drift_m = 0.30;
  GridOptions grid;
  MotionTables tables;
  RelocaliseOptions relocalise;
  // Before every advance (on a route or while looking) the ultrasonic must see the advance plus
  // this much free: the map may lack an obstacle or the pose be off. An ultrasonic misses an
  // echo now and then (a slanted or soft face), so no echo is believed free space only when
  // `range_readings` readings in a row agree.
  double range_clearance_m = 0.10;
  int range_readings = 3;
  bool IsValid(std::string* error) const;
};
LookOptions DefaultLookOptions();

// What the robot knows of the map and of itself, to relocalise.
struct MapView {
  std::vector<MapMarkerPose> markers;
  Layout layout;
  camera::CameraModel camera = camera::ThesisCamera();
  localise::CameraMount mount;
};

struct LookResult {
  Relocalisation decision;  // of the last stop looked from
  int photos = 0;
  int half_turns = 0;
  int moves = 0;                           // safe moves made while ambiguous
  hal::Status status = hal::Status::Ok();  // a HAL failure ends the look (decision: no match)
  std::vector<std::string> log;            // one line per step, for the report
  // Every photo's sightings at the deciding stop (change detection compares them to the map).
  std::vector<SeenMarker> sightings;
  std::vector<double> pans_rad;  // the pans photographed at the deciding stop
};

// Precondition: options.IsValid(). Leaves the camera panned straight ahead.
LookResult LookAndRelocalise(hal::Robot& robot, const Detector& detect, const MapView& map,
                             const LookOptions& options);

// What the ultrasonic allows of an advance of `seconds` (the advance table times `gain`): all of
// it, the longest shorter step that keeps range_clearance_m, or nothing (`why` says so).
struct AdvanceCheck {
  std::optional<double> seconds;
  std::optional<double> range_m;           // the nearest echo; none: nothing within range
  hal::Status status = hal::Status::Ok();  // the sensor failed: no advance
  std::string why;
};
AdvanceCheck CheckAdvance(hal::Robot& robot, const LookOptions& options, double seconds,
                          double gain);

// One photo at `pan_rad` (the servo moved first), its detections in the robot's frame.
hal::Result<std::vector<SeenMarker>> PhotographAt(hal::Robot& robot, const Detector& detect,
                                                  const localise::CameraMount& mount,
                                                  double pan_rad);

}  // namespace otslam::navigate
