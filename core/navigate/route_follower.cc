#include "core/navigate/route_follower.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>

#include "core/util/log.h"

namespace otslam::navigate {

const char* AdvanceModeName(AdvanceMode mode) {
  return mode == AdvanceMode::kConstant ? "constant" : "variable";
}

bool FollowOptions::IsValid(std::string* error) const {
  if (!(constant_advance_s > 0.0) || !(arrive_m > 0.0) || !(heading_tolerance_rad > 0.0) ||
      !(estimate_error_m >= 0.0) || !(estimate_error_m < arrive_m) || !(min_turn_s > 0.0) ||
      !(track_drift_m > 0.0) || !(track_turn_drift_rad > 0.0) || !(track_drift_fraction >= 0.0) ||
      track_min_matched < 1 || track_sure_matched < track_min_matched || max_steps < 1) {
    *error =
        "follow: constant_advance_s, arrive_m, heading_tolerance, min_turn_s, track_drift and "
        "track_turn_drift positive; track_drift_fraction not negative; track_min_matched and "
        "max_steps at least 1; track_sure_matched at least track_min_matched; 0 <= "
        "estimate_error_m < arrive_m";
    return false;
  }
  return plan.IsValid(error) && look.IsValid(error);
}

RouteFollower::RouteFollower(hal::Robot& robot, Detector detect, const MapView& map,
                             const OccupancyGrid* grid, FollowOptions options)
    : robot_(robot),
      detect_(std::move(detect)),
      map_(map),
      grid_(grid),
      options_(std::move(options)) {
  std::string error;
  assert(options_.IsValid(&error));
}

namespace {

// The running mean of measured / tabulated, kept within a factor of 2.5 of the table.
void UpdateGain(double measured, double tabulated, double& gain, int& samples) {
  if (!(tabulated > 1e-6)) return;
  const double ratio = std::clamp(measured / tabulated, 0.4, 2.5);
  gain = (gain * samples + ratio) / (samples + 1);
  ++samples;
}

Eigen::Vector2d XY(const geometry::Pose2& p) { return {p.x, p.y}; }

}  // namespace

bool RouteFollower::Move(hal::Motion motion, double seconds, FollowResult& result) {
  const hal::Status status = robot_.drive().Run(motion, hal::Seconds(seconds));
  if (!status.ok()) {
    result.why =
        std::string("the robot failed to ") + hal::MotionName(motion) + ": " + status.ToString();
    return false;
  }
  (motion == hal::Motion::kForward ? result.advances : result.turns) += 1;
  return true;
}

bool RouteFollower::Relocalise(const PoseGate& gate, FollowStep& step, FollowResult& result,
                               StopView& stop) {
  // Straight ahead first, then outwards, until the markers seen decide the pose near the
  // prediction.
  const std::vector<double> pans = {0.0,       M_PI / 6, -M_PI / 6, M_PI / 3,
                                    -M_PI / 3, M_PI / 2, -M_PI / 2};
  RelocaliseOptions tracking = options_.look.relocalise;
  tracking.min_matched = options_.track_min_matched;
  std::optional<Candidate> best;
  for (double pan : pans) {
    hal::Result<std::vector<SeenMarker>> seen = PhotographAt(robot_, detect_, map_.mount, pan);
    if (!seen.ok()) {
      result.why = "the robot failed to photograph: " + seen.status().ToString();
      return false;
    }
    ++step.photos;
    stop.sightings.insert(stop.sightings.end(), seen.value().begin(), seen.value().end());
    stop.pans_rad.push_back(robot_.pan().Angle());
    if (seen.value().empty()) continue;  // nothing new to decide on
    const ViewModel view{map_.camera, map_.mount, stop.pans_rad};
    const Relocalisation near =
        RelocaliseNear(stop.sightings, map_.markers, map_.layout, view, tracking, gate);
    if (const Candidate* chosen = near.chosen()) {
      // Two markers decide the pose, but loosely (a few centimetres, more across the line of
      // sight): more photos until more markers agree, the last sure answer kept.
      best = *chosen;
      if (chosen->matched >= options_.track_sure_matched) break;
      continue;
    }
    LOG_DEBUG("step " << step.number << ", pan " << std::lround(pan * 180 / M_PI)
                      << " deg: " << near.why);
  }
  if (!best) {
    // Lost, or the prediction was wrong: look around as a kidnapped robot would.
    LookResult look = LookAndRelocalise(robot_, detect_, map_, options_.look);
    step.photos += look.photos;
    ++result.full_relocalisations;
    if (!look.status.ok() || look.decision.chosen() == nullptr) {
      result.why = "lost on the way: " + look.decision.why;
      return false;
    }
    LOG_INFO("step " << step.number
                     << ": not sure near the prediction; looked around: " << look.decision.why);
    best = *look.decision.chosen();
    stop.sightings = look.sightings;
    stop.pans_rad = look.pans_rad;
  }
  if (robot_.pan().Angle() != 0.0) {
    const hal::Status centred = robot_.pan().SetAngle(0.0);
    if (!centred.ok()) {
      result.why = "the robot failed to centre the camera: " + centred.ToString();
      return false;
    }
  }
  step.estimate = best->pose;
  step.matched = best->matched;
  stop.pose = best->pose;
  result.photos += step.photos;
  return true;
}

bool RouteFollower::Replan(const geometry::Pose2& from, const Eigen::Vector2d& goal,
                           FollowResult& result, std::vector<Eigen::Vector2d>& waypoints) {
  const Plan plan = PlanPath(*grid_, XY(from), goal, options_.plan);
  if (!plan.found) {
    result.why = "no route: " + plan.why;
    return false;
  }
  waypoints = plan.waypoints;
  result.routes.push_back(plan.waypoints);
  result.paths.push_back(plan.path);
  return true;
}

FollowResult RouteFollower::Follow(const geometry::Pose2& start,
                                   std::vector<Eigen::Vector2d> waypoints,
                                   std::optional<Eigen::Vector2d> goal) {
  FollowResult result;
  const bool planned = grid_ != nullptr && goal.has_value();
  const double t0 = hal::ToSeconds(robot_.clock().Now());
  geometry::Pose2 pose = start;
  result.trajectory.push_back(pose);
  if (planned) {
    if (!Replan(pose, *goal, result, waypoints)) return result;
  } else {
    result.routes.push_back(waypoints);
  }
  size_t w = 0;
  bool failed = false;
  bool replanned_here = planned;
  const auto replan = [&] {  // from the pose of this stop, once
    replanned_here = true;
    ++result.replans;
    w = 0;
    return Replan(pose, *goal, result, waypoints);
  };
  while (w < waypoints.size()) {
    const Eigen::Vector2d target = waypoints[w];
    const Eigen::Vector2d to = target - XY(pose);
    const double distance = to.norm();
    if (distance < options_.ArrivalRadius()) {
      result.arrivals.push_back({target, static_cast<int>(result.steps.size())});
      ++w;
      continue;
    }
    if (static_cast<int>(result.steps.size()) >= options_.max_steps) {
      result.why = "the step budget (" + std::to_string(options_.max_steps) + ") is spent";
      failed = true;
      break;
    }
    FollowStep step;
    step.number = static_cast<int>(result.steps.size()) + 1;
    step.waypoint = static_cast<int>(w);
    step.predicted = pose;
    const double bearing = geometry::WrapAngle(std::atan2(to.y(), to.x()) - pose.yaw);
    const bool turn = std::abs(bearing) > options_.heading_tolerance_rad;
    PoseGate gate{pose, options_.track_drift_m, options_.track_turn_drift_rad};
    if (turn) {
      step.motion = bearing > 0 ? hal::Motion::kTurnLeft : hal::Motion::kTurnRight;
      step.seconds = std::max(options_.min_turn_s,
                              options_.look.tables.turn.SecondsFor(std::abs(bearing) / turn_gain_));
      const double angle = options_.look.tables.turn.AmountFor(step.seconds) * turn_gain_;
      step.predicted.yaw = geometry::WrapAngle(pose.yaw + (bearing > 0 ? angle : -angle));
      gate.yaw_rad += options_.track_drift_fraction * angle;
    } else {
      if (planned && !replanned_here && !grid_->SegmentSafe(XY(pose), target)) {
        // Drifted off the planned leg (or the map changed): a fresh plan from here. Once per
        // stop: a plan from an unsafe cell leaves it by the nearest safe one, a leg that is
        // unsafe where it starts.
        if (!replan()) {
          failed = true;
          break;
        }
        continue;
      }
      step.motion = hal::Motion::kForward;
      const AdvanceCheck check = CheckAdvance(
          robot_, options_.look,
          options_.advance == AdvanceMode::kVariable
              ? options_.look.tables.advance.LongestStepWithin(distance / advance_gain_)
              : options_.constant_advance_s,
          advance_gain_);
      if (!check.seconds) {
        result.why = check.status.ok() ? "stopped: " + check.why : check.why;
        failed = true;
        break;
      }
      step.seconds = *check.seconds;
      const double ahead = options_.look.tables.advance.AmountFor(step.seconds) * advance_gain_;
      step.predicted.x += ahead * std::cos(pose.yaw);
      step.predicted.y += ahead * std::sin(pose.yaw);
      gate.distance_m += options_.track_drift_fraction * ahead;
    }
    if (!Move(step.motion, step.seconds, result)) {
      failed = true;
      break;
    }
    replanned_here = false;
    StopView stop;
    gate.predicted = step.predicted;
    if (!Relocalise(gate, step, result, stop)) {
      failed = true;
      break;
    }
    if (options_.adapt_gains) {
      if (turn) {
        UpdateGain(std::abs(geometry::WrapAngle(step.estimate.yaw - pose.yaw)),
                   options_.look.tables.turn.AmountFor(step.seconds), turn_gain_,
                   gain_samples_turn_);
      } else {
        UpdateGain((XY(step.estimate) - XY(pose)).norm(),
                   options_.look.tables.advance.AmountFor(step.seconds), advance_gain_,
                   gain_samples_advance_);
      }
    }
    LOG_INFO("step " << step.number << ": " << hal::MotionName(step.motion) << " "
                     << std::lround(1000 * step.seconds) << " ms toward waypoint " << w
                     << ": predicted " << PoseText(step.predicted) << ", re-localised "
                     << PoseText(step.estimate) << " on " << step.matched << " markers ("
                     << step.photos << " photos)");
    pose = step.estimate;
    step.robot_time_s = hal::ToSeconds(robot_.clock().Now());
    result.trajectory.push_back(pose);
    result.steps.push_back(step);
    if (observer_ && observer_(stop) && planned && !replan()) {
      failed = true;
      break;
    }
  }
  result.final_pose = pose;
  result.reached = !failed && w >= waypoints.size();
  if (result.reached) {
    char text[128];
    std::snprintf(text, sizeof text,
                  "reached the last waypoint in %zu motions (%d advances, %d turns)",
                  result.steps.size(), result.advances, result.turns);
    result.why = text;
  }
  result.robot_seconds = hal::ToSeconds(robot_.clock().Now()) - t0;
  result.turn_gain = turn_gain_;
  result.advance_gain = advance_gain_;
  return result;
}

}  // namespace otslam::navigate
