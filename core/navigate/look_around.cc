#include "core/navigate/look_around.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/navigate/route_follower.h"
#include "core/util/log.h"

namespace otslam::navigate {

LookOptions DefaultLookOptions() {
  LookOptions options;
  for (int deg = -90; deg <= 90; deg += 30) options.sweep_pans_rad.push_back(deg * M_PI / 180.0);
  return options;
}

bool LookOptions::IsValid(std::string* error) const {
  if (sweep_pans_rad.empty() || sure_matched < 1 || max_half_turns < 0 || !(turn_drift_m > 0.0) ||
      max_moves < 0 || !(max_move_m >= min_move_m) || !(min_move_m > 0.0) ||
      !(move_drift_m > 0.0) || !(range_clearance_m >= 0.0) || range_readings < 1) {
    *error =
        "look: at least one sweep pan, sure_matched at least 1, max_half_turns not negative, "
        "turn_drift_m positive, max_moves not negative, 0 < min_move_m <= max_move_m, "
        "move_drift_m positive, range_clearance_m not negative, range_readings at least 1";
    return false;
  }
  return relocalise.IsValid(error) && grid.IsValid(error) && tables.advance.IsValid(error) &&
         tables.turn.IsValid(error);
}

hal::Result<std::vector<SeenMarker>> PhotographAt(hal::Robot& robot, const Detector& detect,
                                                  const localise::CameraMount& mount,
                                                  double pan_rad) {
  const hal::PanRange range = robot.pan().Range();
  const double pan = std::clamp(pan_rad, range.min_rad, range.max_rad);
  if (robot.pan().Angle() != pan) {
    const hal::Status moved = robot.pan().SetAngle(pan);
    if (!moved.ok()) return moved;
  }
  hal::Result<hal::Photo> photo = robot.camera().Capture();
  if (!photo.ok()) return photo.status();
  return SeenInPhoto(detect(photo.value().image), mount, pan, photo.value().number);
}

AdvanceCheck CheckAdvance(hal::Robot& robot, const LookOptions& options, double seconds,
                          double gain) {
  AdvanceCheck check;
  for (int k = 0; k < options.range_readings && !check.range_m; ++k) {
    const hal::Result<hal::RangeReading> range = robot.range().Measure();
    if (!range.ok()) {
      check.status = range.status();
      check.why = "the ultrasonic failed: " + range.status().ToString();
      return check;
    }
    check.range_m = range->distance_m;
  }
  if (!check.range_m) {  // nothing within the sensor's range
    check.seconds = seconds;
    return check;
  }
  LOG_DEBUG("ultrasonic: " << std::lround(100 * *check.range_m) << " cm ahead");
  const explore::MotionTable& table = options.tables.advance;
  const double room = (*check.range_m - options.range_clearance_m) / gain;
  if (table.AmountFor(seconds) <= room) {
    check.seconds = seconds;
  } else if (const double shorter = table.LongestStepWithin(room);
             table.AmountFor(shorter) <= room) {
    check.seconds = shorter;
  } else {
    char text[160];
    std::snprintf(text, sizeof text,
                  "the ultrasonic sees an obstacle %.0f cm ahead, too close for the shortest "
                  "advance",
                  100 * *check.range_m);
    check.why = text;
  }
  return check;
}

namespace {

// One stop: the straight-ahead photo (when `ahead_first`), then the sweep unless it decided.
struct Stop {
  Relocalisation decision;
  std::vector<SeenMarker> sightings;
  std::vector<double> pans;
};

hal::Status LookFromHere(hal::Robot& robot, const Detector& detect, const MapView& map,
                         const LookOptions& options, bool ahead_first, LookResult& result,
                         Stop& stop) {
  const auto photograph = [&](double pan) -> hal::Status {
    hal::Result<std::vector<SeenMarker>> seen = PhotographAt(robot, detect, map.mount, pan);
    if (!seen.ok()) return seen.status();
    ++result.photos;
    stop.sightings.insert(stop.sightings.end(), seen.value().begin(), seen.value().end());
    stop.pans.push_back(robot.pan().Angle());
    return hal::Status::Ok();
  };
  const auto decide = [&] {
    ViewModel view{map.camera, map.mount, stop.pans};
    stop.decision = Relocalise(stop.sightings, map.markers, map.layout, view, options.relocalise);
  };
  if (ahead_first) {
    if (hal::Status s = photograph(0.0); !s.ok()) return s;
    decide();
    result.log.push_back("straight ahead: " + stop.decision.why);
    // Alone it decides only when it explains every marker it saw: one it cannot place may be
    // the sign of a changed room or of the wrong end of a symmetric one.
    const Candidate* chosen = stop.decision.chosen();
    if (chosen && chosen->matched >= options.sure_matched &&
        chosen->matched == static_cast<int>(stop.decision.seen.size()))
      return hal::Status::Ok();
  }
  for (double pan : options.sweep_pans_rad) {
    if (ahead_first && pan == 0.0) continue;  // already taken
    if (hal::Status s = photograph(pan); !s.ok()) return s;
  }
  decide();
  char text[64];
  std::snprintf(text, sizeof text, "pan sweep (%zu photos): ", stop.pans.size());
  result.log.push_back(text + stop.decision.why);
  return hal::Status::Ok();
}

}  // namespace

namespace {

// Of the headings around the robot, the one along which it can advance farthest (up to
// `max_m`) whichever of `hypotheses` is true: the free run on the grid, taken at its shortest
// over the hypotheses and over lines 15 degrees either side (the turn before it is timed, not
// measured). Returns (relative heading, distance).
std::pair<double, double> SafestMove(const OccupancyGrid& grid,
                                     const std::vector<geometry::Pose2>& hypotheses, double max_m) {
  std::pair<double, double> best{0.0, 0.0};
  for (int deg : {0, 45, -45, 90, -90, 135, -135, 180}) {
    const double heading = deg * M_PI / 180.0;
    double run = max_m;
    for (const geometry::Pose2& h : hypotheses) {
      for (double spread : {-15.0, 0.0, 15.0}) {
        const double yaw = h.yaw + heading + spread * M_PI / 180.0;
        const Eigen::Vector2d from(h.x, h.y), along(std::cos(yaw), std::sin(yaw));
        double free = 0.0;
        while (free + 0.02 <= run && grid.SafeAt(from + (free + 0.02) * along)) free += 0.02;
        run = std::min(run, free);
      }
    }
    if (run > best.second + 0.04) best = {heading, run};  // a clearly longer run, else the turn
  }
  return best;
}

geometry::Pose2 Moved(const geometry::Pose2& h, double heading, double distance) {
  const double yaw = geometry::WrapAngle(h.yaw + heading);
  return {h.x + distance * std::cos(yaw), h.y + distance * std::sin(yaw), yaw};
}

}  // namespace

LookResult LookAndRelocalise(hal::Robot& robot, const Detector& detect, const MapView& map,
                             const LookOptions& options) {
  LookResult result;
  Stop stop;
  result.status = LookFromHere(robot, detect, map, options, true, result, stop);
  std::optional<OccupancyGrid> grid;
  while (result.status.ok() && stop.decision.verdict == Relocalisation::Verdict::kAmbiguous) {
    // The places still possible, and where each would be after the next action.
    std::vector<geometry::Pose2> hypotheses;
    for (const Candidate& c : stop.decision.candidates) {
      if (c.score > stop.decision.candidates.front().score - options.relocalise.min_margin)
        hypotheses.push_back(c.pose);
    }
    double drift = options.turn_drift_m;
    if (result.half_turns < options.max_half_turns) {
      const double quarter_s = options.tables.turn.SecondsFor(M_PI / 2);
      for (int k = 0; k < 2 && result.status.ok(); ++k)
        result.status = robot.drive().Run(hal::Motion::kTurnLeft, hal::Seconds(quarter_s));
      ++result.half_turns;
      result.log.push_back("still ambiguous: a half turn in place to see the rest of the room");
      for (geometry::Pose2& h : hypotheses) h = Moved(h, M_PI, 0.0);
    } else if (result.moves < options.max_moves && !map.layout.walls.empty()) {
      // Moving on an unsure pose is refused, except along a line that is safe whichever of the
      // possible places the robot is at: from there the room looks different.
      if (!grid) grid.emplace(map.layout, options.grid);
      const auto [heading, run] = SafestMove(*grid, hypotheses, options.max_move_m);
      if (run < options.min_move_m) {
        result.log.push_back("still ambiguous, and no move is safe from every possible place");
        break;
      }
      if (std::abs(heading) > 1e-9) {
        result.status =
            robot.drive().Run(heading > 0 ? hal::Motion::kTurnLeft : hal::Motion::kTurnRight,
                              hal::Seconds(options.tables.turn.SecondsFor(std::abs(heading))));
      }
      AdvanceCheck check;
      if (result.status.ok())
        check =
            CheckAdvance(robot, options, options.tables.advance.LongestStepWithin(run * 0.8), 1.0);
      if (result.status.ok()) result.status = check.status;
      if (result.status.ok() && !check.seconds) {
        result.log.push_back("still ambiguous, and no move: " + check.why);
        break;
      }
      if (result.status.ok())
        result.status = robot.drive().Run(hal::Motion::kForward, hal::Seconds(*check.seconds));
      ++result.moves;
      const double advanced = options.tables.advance.AmountFor(check.seconds.value_or(0.0));
      char text[160];
      std::snprintf(text, sizeof text,
                    "still ambiguous: turn %.0f deg and advance %.0f cm, a move safe from all %zu "
                    "possible places",
                    heading * 180.0 / M_PI, 100 * advanced, hypotheses.size());
      result.log.push_back(text);
      for (geometry::Pose2& h : hypotheses) h = Moved(h, heading, advanced);
      drift = options.move_drift_m;
    } else {
      break;
    }
    if (!result.status.ok()) break;
    stop = Stop{};
    result.status = LookFromHere(robot, detect, map, options, false, result, stop);
    // What this stop allows must also be one of the places possible before the action, carried
    // through it: the others contradict what was seen before.
    std::vector<Candidate>& candidates = stop.decision.candidates;
    const size_t before = candidates.size();
    candidates.erase(
        std::remove_if(candidates.begin(), candidates.end(),
                       [&](const Candidate& c) {
                         return std::none_of(
                             hypotheses.begin(), hypotheses.end(), [&](const geometry::Pose2& h) {
                               return std::hypot(h.x - c.pose.x, h.y - c.pose.y) < drift;
                             });
                       }),
        candidates.end());
    if (candidates.size() < before) {
      Decide(stop.decision, options.relocalise);
      char text[200];
      if (candidates.empty()) {
        std::snprintf(text, sizeof text,
                      "no match: all %zu candidates of this look contradict the earlier looks "
                      "(none within %.0f cm of where a place possible before would be now)",
                      before, 100 * drift);
        stop.decision.why = text;
        result.log.push_back(stop.decision.why);
      } else {
        std::snprintf(text, sizeof text, "%zu of %zu candidates contradict the earlier looks: ",
                      before - candidates.size(), before);
        result.log.push_back(text + stop.decision.why);
      }
    }
  }
  if (robot.pan().Angle() != 0.0 && result.status.ok()) result.status = robot.pan().SetAngle(0.0);
  if (!result.status.ok()) {
    result.log.push_back("stopped: " + result.status.ToString());
    stop.decision.verdict = Relocalisation::Verdict::kNoMatch;
    stop.decision.why = "the robot failed while looking: " + result.status.ToString();
  }
  result.decision = std::move(stop.decision);
  result.sightings = std::move(stop.sightings);
  result.pans_rad = std::move(stop.pans);
  return result;
}

}  // namespace otslam::navigate
