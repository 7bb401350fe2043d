#include "core/explore/explorer.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/markers/edge_sharpness.h"
#include "core/util/log.h"

namespace otslam::explore {
namespace {

constexpr double kDeg = 180.0 / M_PI;

// Markers this much nearer than the reference are not on the wall ahead.
constexpr double kSameWallDepthM = 0.15;

// The uncertainty of a pose fixed on the origin's first sighting (it defines the map frame),
// of one fixed through a single marker by eq. 3.4 or 3.5-3.6, and the least any fix claims.
constexpr double kFirstFixPositionSdM = 0.02;
constexpr double kFirstFixYawSdRad = 1.0 / kDeg;
constexpr double kMarkerFixPositionSdM = 0.05;
constexpr double kMarkerFixYawSdRad = 5.0 / kDeg;
constexpr double kLeastPositionSdM = 0.01;
constexpr double kLeastYawSdRad = 0.5 / kDeg;

// No pixel reached `level`: the photo saw no light.
bool IsBlack(const cv::Mat& image, int level) {
  double brightest = 0.0;
  cv::minMaxLoc(image.reshape(1), nullptr, &brightest);
  return brightest < level;
}

}  // namespace

std::vector<bool> Explorer::Blurred(const cv::Mat& image,
                                    const std::vector<markers::MarkerDetection>& detections) const {
  std::vector<bool> blurred(detections.size(), false);
  if (detections.empty() || !std::isfinite(options_.blur_max_edge_px)) return blurred;
  cv::Mat grey = image;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  for (size_t i = 0; i < detections.size(); ++i) {
    const std::optional<double> width = markers::WidestSquareEdgePx(grey, detections[i]);
    LOG_DEBUG("explore: marker " << detections[i].id << ": widest square edge "
                                 << width.value_or(-1.0) << " px");
    blurred[i] = width && *width > options_.blur_max_edge_px;
  }
  return blurred;
}

const char* PoseSourceName(PoseSource source) {
  switch (source) {
    case PoseSource::kNone:
      return "none";
    case PoseSource::kOrigin:
      return "origin";
    case PoseSource::kChained:
      return "chained";
    case PoseSource::kMapped:
      return "map";
    case PoseSource::kSameStop:
      return "same-stop";
    case PoseSource::kPredicted:
      return "predicted";
  }
  return "?";
}

Explorer::Explorer(hal::Robot& robot, Detector detect, PhotoSink sink, ExploreOptions options)
    : robot_(robot), detect_(std::move(detect)), sink_(std::move(sink)), options_(options) {
  std::string why;
  assert(options_.IsValid(&why) && "explore options must be valid");
  (void)why;
}

ExploreSummary Explorer::Run() {
  State state = State::kIn;
  while (state != State::kFin) {
    Facts facts;
    bool ok = true;
    switch (state) {
      case State::kIn:
        ok = CheckRobot(facts);
        break;
      case State::kA:
        if (!CheckEnd(facts)) ok = TakePhoto(facts);
        break;
      case State::kB:
        break;  // the detections came with the photo (the thesis received them here)
      case State::kC:
        if (!CheckEnd(facts)) ok = CheckRange(facts);
        break;
      case State::kD:
        PickReference();
        break;
      case State::kE:
        CheckOrientation(facts);
        // Ours (ExploreOptions::against_map): a photo that leads to an adjust is localised too
        // (the thesis goes back to C_a first), so that dead reckoning through the adjust starts
        // from its fix instead of the evasion's guess.
        if (facts.orientation_adjust && options_.against_map) Localise(photo_);
        break;
      case State::kF:
        CheckLateral(facts);
        if (facts.lateral_adjust && options_.against_map) Localise(photo_);
        break;
      case State::kG:
        Localise(photo_);
        break;
      case State::kH:
        ok = UpdateMap();
        break;
      case State::kI:
        ok = LateralAdjust();
        break;
      case State::kJ:
        ok = OrientationAdjust();
        break;
      case State::kK:
        if (!CheckEnd(facts)) ok = CheckAhead(facts);
        break;
      case State::kL:
        ok = Advance();
        break;
      case State::kM:
        ok = Evade();
        break;
      case State::kFin:
        break;
    }
    facts.hal_error = !ok;
    const State next = Next(state, facts);
    LOG_DEBUG("explore: " << StateName(state) << " (" << StateDescription(state) << ") -> "
                          << StateName(next));
    if (observer_) observer_(state, next);
    state = next;
  }
  if (!photo_emitted_ && photos_ > 0) Emit(photo_);
  // Leave the robot still and looking ahead, whatever ended the run.
  hal::Status stop = robot_.drive().Stop();
  if (!stop.ok()) LOG_ERROR("explore: C_fin: stopping the motors failed: " << stop.ToString());
  ExploreSummary summary;
  summary.completed = loop_closed_;
  summary.end_reason = error_;
  summary.photos = photos_;
  summary.evasions = evasions_;
  summary.seconds = hal::ToSeconds(robot_.clock().Now());
  summary.T_map_origin = T_map_origin_;
  LOG_INFO("explore: C_fin: " << summary.end_reason << " (" << photos_ << " photos, " << evasions_
                              << " evasions, " << summary.seconds << " s)");
  return summary;
}

bool Explorer::Fail(const std::string& what, const hal::Status& status) {
  error_ = "HAL error during " + what + ": " + status.ToString();
  LOG_ERROR("explore: " << error_ << "; stopping the motors");
  (void)robot_.drive().Stop();
  return false;
}

std::optional<std::string> Explorer::EndReason() const {
  if (loop_closed_) {
    return "loop closed: the origin was seen again after " + std::to_string(evasions_) +
           " evasions";
  }
  if (!T_map_origin_ && photos_ >= options_.origin_within_photos) {
    return "no origin: none of the first " + std::to_string(photos_) +
           " photos founded the map (no wall marker in view squarely and near enough: the "
           "origin marker hidden, in glare or in shadow?); the robot stopped where it stood";
  }
  if (photos_ >= options_.max_photos) {
    return "budget spent: " + std::to_string(photos_) + " photos";
  }
  if (hal::ToSeconds(robot_.clock().Now()) >= options_.max_seconds) {
    return "budget spent: " + std::to_string(options_.max_seconds) + " s of robot time";
  }
  return std::nullopt;
}

bool Explorer::CheckEnd(Facts& facts) {
  std::optional<std::string> reason = EndReason();
  if (!reason) return false;
  facts.finished = true;
  error_ = *reason;
  return true;
}

bool Explorer::CheckRobot(Facts& facts) {
  // C_in: the thesis checked its connections to both servers; here every device answers once.
  hal::Status pan = robot_.pan().SetAngle(0.0);
  if (!pan.ok()) return Fail("C_in (camera pan)", pan);
  hal::Result<hal::RangeReading> range = robot_.range().Measure();
  if (!range.ok()) return Fail("C_in (ultrasonic)", range.status());
  facts.robot_ready = true;
  return true;
}

bool Explorer::Capture(State state, double pan_rad, PhotoRecord& photo, bool retake_empty) {
  // The photo before this one is done with, whichever way its states went: the map gets the
  // photos in order.
  if (photos_ > 0 && !photo_emitted_) Emit(photo_);
  hal::Result<hal::Photo> shot = robot_.camera().Capture();
  std::vector<markers::MarkerDetection> detections;
  std::vector<bool> blurred;
  // Retakes of a late, black or blurred photo, which photo_retakes bounds. The one retake of an
  // empty photo is not among them: a side look often shows a bare wall, and two dropped frames
  // after it must not end the run.
  int retakes = 0;
  for (bool first = true;; first = false) {
    const bool late = !shot.ok() && shot.status().code() == hal::StatusCode::kTimeout;
    const bool black = shot.ok() && IsBlack(shot->image, options_.black_level);
    detections.clear();
    if (shot.ok() && !black) detections = detect_(shot->image);
    blurred = shot.ok() ? Blurred(shot->image, detections) : std::vector<bool>();
    const bool any_blurred = std::find(blurred.begin(), blurred.end(), true) != blurred.end();
    // A smear can hide every marker: a photo that shows none is taken once more.
    const bool empty = shot.ok() && !black && detections.empty() && options_.retake_empty_photos &&
                       retake_empty && first;
    if (!(late || black || any_blurred || empty)) break;
    if (!empty && retakes++ == options_.photo_retakes) break;
    LOG_WARNING("explore: " << StateName(state) << ": photo " << next_photo_number_ << " "
                            << (late    ? "did not come"
                                : black ? "saw no light"
                                : empty ? "showed no marker"
                                        : "came blurred (a marker's edges smeared)")
                            << "; taking it again");
    shot = robot_.camera().Capture();
  }
  if (!shot.ok()) return Fail(std::string(StateName(state)) + " (camera)", shot.status());
  photo = PhotoRecord{};
  photo.number = next_photo_number_++;
  photo.stamp_s = hal::ToSeconds(shot->stamp);
  photo.pan_rad = pan_rad;
  photo.state = state;
  photo.evasions = evasions_;
  photo.stop = motions_;
  // Still blurred after the retakes: the smeared markers stay out (their corners moved along
  // the smear, their poses are off by degrees); the sharp ones count.
  for (size_t i = 0; i < detections.size(); ++i) {
    if (blurred[i]) {
      LOG_WARNING("explore: " << StateName(state) << ": photo " << photo.number << ": marker "
                              << detections[i].id << " left out, blurred");
    } else {
      photo.detections.push_back(detections[i]);
    }
  }
  ++photos_;
  LOG_INFO("explore: " << StateName(state) << ": photo " << photo.number << ", "
                       << photo.detections.size() << " markers, pan " << std::lround(pan_rad * kDeg)
                       << " deg");
  return true;
}

bool Explorer::TakePhoto(Facts& facts) {
  if (!Capture(State::kA, robot_.pan().Angle(), photo_)) return false;
  photo_emitted_ = false;
  range_m_.reset();
  facts.markers_in_photo = !photo_.detections.empty();
  return true;
}

std::vector<size_t> Explorer::Emit(const PhotoRecord& photo) {
  if (&photo == &photo_) photo_emitted_ = true;
  return sink_(photo);
}

bool Explorer::PanTo(double angle_rad, const char* why) {
  const hal::PanRange range = robot_.pan().Range();
  // Short of the end stops by the margin (a range narrower than two margins: its middle).
  const double middle = 0.5 * (range.min_rad + range.max_rad);
  const double low = std::min(range.min_rad + options_.pan_end_margin_rad, middle);
  const double high = std::max(range.max_rad - options_.pan_end_margin_rad, middle);
  hal::Status status = robot_.pan().SetAngle(std::clamp(angle_rad, low, high));
  return status.ok() || Fail(why, status);
}

bool Explorer::Verify(const PhotoRecord& photo, const std::vector<size_t>& detections) {
  if (!photo.localised() || options_.verify_max_per_stop == 0) return true;
  // The new markers, then those a verifying photo sees for the first time in turn (the panned
  // camera shows what the straight one did not), until the stop's budget is spent.
  struct Target {
    Eigen::Vector3d t_camera_marker;
    double pan_rad;
    int id;
    int photo;
  };
  std::deque<Target> targets;
  const auto add = [&](const PhotoRecord& seen, const std::vector<size_t>& fresh) {
    for (size_t i : fresh) {
      targets.push_back({seen.detections[i].T_camera_marker.translation(), seen.pan_rad,
                         seen.detections[i].id, seen.number});
    }
  };
  add(photo, detections);
  for (int taken = 0; !targets.empty() && taken < options_.verify_max_per_stop; ++taken) {
    const Target target = targets.front();
    targets.pop_front();
    const Eigen::Vector3d& t = target.t_camera_marker;
    // Pan so the marker sits on the optical axis (camera x is to the right).
    if (!PanTo(target.pan_rad + std::atan2(-t.x(), t.z()), "camera pan to verify")) return false;
    PhotoRecord check;
    if (!Capture(photo.state, robot_.pan().Angle(), check)) return false;
    LOG_INFO("explore: " << StateName(photo.state) << ": photo " << check.number << " verifies "
                         << "marker " << target.id << " of photo " << target.photo);
    Localise(check);
    const std::vector<size_t> fresh = Emit(check);
    if (check.localised() && options_.verify_new_in_verifying) add(check, fresh);
  }
  return PanTo(photo.pan_rad, "camera pan back");
}

bool Explorer::MeasureRange(const char* why, std::optional<double>* distance_m) {
  // A near echo is measured again: one phantom echo must not start an evasion or a back-off.
  // The median of the readings counts "no echo" as far.
  std::vector<double> readings;
  do {
    hal::Result<hal::RangeReading> reading = robot_.range().Measure();
    if (!reading.ok()) return Fail(why, reading.status());
    readings.push_back(reading->distance_m.value_or(std::numeric_limits<double>::infinity()));
  } while (readings.front() < options_.ultrasonic_threshold_m &&
           static_cast<int>(readings.size()) < 1 + options_.ultrasonic_confirm_readings);
  std::nth_element(readings.begin(), readings.begin() + readings.size() / 2, readings.end());
  const double median = readings[readings.size() / 2];
  if (readings.size() > 1) {
    LOG_INFO("explore: " << why << ": near echo measured " << readings.size() << " times, median "
                         << median << " m");
  }
  *distance_m = std::isfinite(median) ? std::optional<double>(median) : std::nullopt;
  return true;
}

bool Explorer::CheckRange(Facts& facts) {
  if (!MeasureRange("ultrasonic check", &range_m_)) return false;
  facts.range_too_close = range_m_ && *range_m_ < options_.ultrasonic_threshold_m;
  if (facts.range_too_close) LOG_INFO("explore: ultrasonic " << *range_m_ << " m: too close");
  return true;
}

void Explorer::PickReference() {
  photo_.reference = localise::SelectReference(photo_.detections, options_.reference);
}

Eigen::Vector3d Explorer::InBase(const markers::MarkerDetection& detection) const {
  return localise::BaseFromCamera(options_.camera_mount, photo_.pan_rad) *
         detection.T_camera_marker.translation();
}

void Explorer::CheckOrientation(Facts& facts) {
  if (!photo_.reference || photo_.pan_rad != 0.0) return;
  const Eigen::Isometry3d& T_camera_reference =
      photo_.detections[*photo_.reference].T_camera_marker;
  const double error = localise::FacingError(T_camera_reference);
  // Turns are measured only through a reference near enough for its facing to be read well.
  const bool measures =
      localise::FloorDistance(T_camera_reference) <= options_.turn_measure_max_range_m;
  if (error_before_adjust_ && measures) {
    // What the last turn really did, from the photos either side of it: the robot's turns
    // differ from Table 3.3 with the battery and the floor.
    const double turned = std::abs(*error_before_adjust_ - error);
    const double table = options_.turn_table.AmountFor(options_.orientation_turn_s);
    if (turned < 3.0 * table) measured_turn_rad_[orientation_turn_sign_ > 0] = turned;
  }
  error_before_adjust_.reset();
  // What the straight motions since the last facing measurement turned the robot (its facing
  // error grows as the robot turns left); a reference on another wall says nothing.
  const double drifted =
      facing_before_straight_ ? error - *facing_before_straight_ - turned_since_facing_rad_ : 0.0;
  if (measures && facing_before_straight_ && only_straight_since_facing_ &&
      std::abs(drifted) < AdvanceDrift::kMaxTurnRad &&
      advance_drift_.Add(drifted, straight_since_facing_m_)) {
    LOG_INFO("explore: C_e: " << straight_since_facing_m_ << " m straight turned the robot "
                              << drifted * kDeg << " deg; drift "
                              << advance_drift_.RatePerM().value_or(0.0) * kDeg << " deg/m ("
                              << advance_drift_.samples() << " samples)");
  }
  facing_before_straight_ = measures ? std::optional<double>(error) : std::nullopt;
  straight_since_facing_m_ = 0.0;
  turned_since_facing_rad_ = 0.0;
  only_straight_since_facing_ = true;
  // Bang-bang that never makes things worse: a turn of `step` only reduces the error when the
  // error exceeds half the step, so the robot does not swing across the dead band for ever.
  const int sign = error > 0.0 ? -1 : +1;  // positive error: turn right
  const double step = AdjustTurnRad(sign);
  if (std::abs(error) <= std::max(options_.orientation_deadband_rad, 0.5 * step)) return;
  facts.orientation_adjust = true;
  orientation_turn_sign_ = sign;
  pending_error_ = measures ? std::optional<double>(error) : std::nullopt;
  LOG_INFO("explore: C_e: reference turned by " << error * kDeg << " deg: adjust");
}

void Explorer::CheckLateral(Facts& facts) {
  if (photo_.pan_rad != 0.0) return;
  if (lateral_blocked_) {
    // The last step sideways was blocked: asking again would only turn the robot to and fro
    // (and skip the localisation each time); the advance or the evasion decides instead.
    lateral_blocked_ = false;
    return;
  }
  // The nearest marker on each side of the path (thesis: by d = sqrt(t_x^2 + t_z^2)), leaving
  // out the reference and the wall it is on.
  std::optional<double> reference_depth;
  if (photo_.reference) reference_depth = InBase(photo_.detections[*photo_.reference]).x();
  double nearest[2] = {std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::infinity()};  // left, right
  double gap[2] = {0.0, 0.0};
  for (size_t i = 0; i < photo_.detections.size(); ++i) {
    if (photo_.reference && i == *photo_.reference) continue;
    const markers::MarkerDetection& d = photo_.detections[i];
    const Eigen::Vector3d p = InBase(d);
    if (d.id == options_.reference.wall_marker_id && reference_depth &&
        p.x() > *reference_depth - kSameWallDepthM) {
      continue;
    }
    const int side = p.y() > 0.0 ? 0 : 1;
    const double distance = localise::FloorDistance(d.T_camera_marker);
    if (distance < nearest[side]) {
      nearest[side] = distance;
      gap[side] = std::abs(p.y()) - options_.robot_half_width_m;
    }
  }
  // A marker within the robot's width is ahead, not beside: the evasion deals with it.
  for (int side = 0; side < 2; ++side) {
    if (std::isfinite(nearest[side]) && gap[side] > 0.0 &&
        gap[side] < options_.lateral_clearance_m) {
      facts.lateral_adjust = true;
      lateral_turn_sign_ = side == 0 ? -1 : +1;  // step away from it
      LOG_INFO("explore: C_f: marker " << gap[side] << " m beside the path on the "
                                       << (side == 0 ? "left" : "right") << ": adjust");
      return;
    }
  }
  const std::array<double, 2> box_gap = MappedBoxGaps();
  for (int side = 0; side < 2; ++side) {
    if (box_gap[side] < options_.lateral_clearance_m) {
      facts.lateral_adjust = true;
      lateral_turn_sign_ = side == 0 ? -1 : +1;
      LOG_INFO("explore: C_f: mapped box " << box_gap[side] << " m beside the path on the "
                                           << (side == 0 ? "left" : "right") << ": adjust");
      return;
    }
  }
}

std::array<double, 2> Explorer::MappedBoxGaps() const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!(options_.lateral_mapped_box_side_m > 0.0) || !options_.against_map || !known_markers_ ||
      !predicted_base_) {
    return {kInf, kInf};
  }
  return BoxGapsBesidePath(*predicted_base_, known_markers_(),
                           {options_.reference.wall_marker_id, options_.lateral_mapped_box_side_m,
                            options_.robot_half_width_m, options_.evasion_distance_m});
}

std::optional<Eigen::Isometry3d> Explorer::PredictedCamera(double pan_rad) const {
  if (!predicted_base_) return std::nullopt;
  return localise::CameraPose(*predicted_base_, options_.camera_mount, pan_rad);
}

std::optional<double> Explorer::Miss(const Eigen::Isometry3d& T_map_camera, double pan_rad) const {
  if (!predicted_base_) return 0.0;
  const geometry::Pose2 base = localise::BasePose(T_map_camera, options_.camera_mount, pan_rad);
  if (std::abs(geometry::WrapAngle(base.yaw - predicted_base_->yaw)) > options_.heading_gate_rad) {
    return std::nullopt;
  }
  return std::hypot(base.x - predicted_base_->x, base.y - predicted_base_->y);
}

bool Explorer::FindOrigin(PhotoRecord& photo) const {
  if (!T_map_origin_) return false;
  // Eq. 3.4 when a wall marker can be the origin; before any prediction only the one that
  // founded the map (on the photo that chose the origin), or the reference (the first photo of
  // a resumed run).
  double best = options_.origin_gate_m;
  bool found = false;
  for (size_t i = 0; i < photo.detections.size(); ++i) {
    const markers::MarkerDetection& d = photo.detections[i];
    if (d.id != options_.reference.wall_marker_id) continue;
    if (!predicted_base_ && (photo.origin ? *photo.origin : photo.reference) != i) continue;
    const Eigen::Isometry3d candidate =
        localise::CameraFromOrigin(*T_map_origin_, d.T_camera_marker);
    const std::optional<double> miss = Miss(candidate, photo.pan_rad);
    if (miss && *miss < best) {
      best = *miss;
      photo.T_map_camera = candidate;
      photo.origin_range_m = localise::FloorDistance(d.T_camera_marker);
      found = true;
    }
  }
  return found;
}

bool Explorer::FindChain(PhotoRecord& photo, bool anchored) const {
  if (!predicted_base_) return false;
  // Eq. 3.5-3.6 through the marker pairing (same ID) with a recent photo that best agrees with
  // dead reckoning, among the anchored photos or the others (Localise tries the anchored ones
  // first, for a chain from a predicted pose only fixes that pose's error in place).
  double best = options_.match_gate_m;
  bool found = false;
  for (const PhotoRecord& earlier : recent_) {
    if (earlier.anchored != anchored) continue;
    for (const markers::MarkerDetection& now : photo.detections) {
      for (const markers::MarkerDetection& before : earlier.detections) {
        if (before.id != now.id) continue;
        const Eigen::Isometry3d candidate = localise::ChainThroughMarker(
            earlier.T_map_camera, before.T_camera_marker, now.T_camera_marker);
        const std::optional<double> miss = Miss(candidate, photo.pan_rad);
        if (miss && *miss < best) {
          best = *miss;
          photo.T_map_camera = candidate;
          found = true;
        }
      }
    }
  }
  if (found) photo.anchored = anchored;
  return found;
}

bool Explorer::FixOnMap(PhotoRecord& photo) const {
  if (!options_.against_map || !known_markers_ || !predicted_base_) return false;
  const std::vector<localise::KnownMarker> known = known_markers_();
  if (known.empty()) return false;
  const localise::PoseBelief prior{*predicted_base_,
                                   std::max(predicted_position_sd_m_, kLeastPositionSdM),
                                   std::max(predicted_yaw_sd_rad_, kLeastYawSdRad)};
  const std::optional<localise::MapFix> fix = localise::FixAgainstMap(
      prior, photo.detections, options_.camera_mount, photo.pan_rad, known, options_.map_fix);
  if (!fix) return false;
  photo.T_map_camera = localise::CameraPose(fix->belief.pose, options_.camera_mount, photo.pan_rad);
  // The origin among the markers closes the loop as eq. 3.4 would (Localise).
  const auto origin = std::find_if(fix->matches.begin(), fix->matches.end(),
                                   [](const std::pair<size_t, int>& m) { return m.second == 0; });
  photo.source = origin != fix->matches.end() ? PoseSource::kOrigin : PoseSource::kMapped;
  if (origin != fix->matches.end()) {
    photo.origin_range_m = localise::FloorDistance(photo.detections[origin->first].T_camera_marker);
  }
  photo.anchored = true;
  photo.position_sd_m = fix->belief.position_sd_m;
  photo.yaw_sd_rad = fix->belief.yaw_sd_rad;
  LOG_DEBUG("explore: C_g: photo " << photo.number << ": map fix on " << fix->matches.size()
                                   << " markers, sd " << photo.position_sd_m << " m, "
                                   << photo.yaw_sd_rad * kDeg << " deg");
  return true;
}

void Explorer::GrowUncertainty(double turn_rad, double advance_m) {
  predicted_yaw_sd_rad_ =
      std::hypot(predicted_yaw_sd_rad_, options_.turn_sd_fraction * std::abs(turn_rad));
  predicted_position_sd_m_ +=
      std::abs(advance_m) * (options_.advance_sd_per_m + predicted_yaw_sd_rad_);
}

double Explorer::AdjustTurnRad(int sign) const {
  return measured_turn_rad_[sign > 0].value_or(
      options_.turn_table.AmountFor(options_.orientation_turn_s));
}

geometry::Pose2 Explorer::Straight(double signed_m) const {
  // The heading changes evenly along the way: half of it before the chord, half after.
  const double half_turn = 0.5 * advance_drift_.RatePerM().value_or(0.0) * signed_m;
  return geometry::Pose2{0.0, 0.0, half_turn} * geometry::Pose2{signed_m, 0.0, half_turn};
}

void Explorer::Localise(PhotoRecord& photo, bool keep_stop_pose) {
  const bool first_fix = !T_map_origin_;
  if (!T_map_origin_) {
    // The first reference marker chosen near enough is the map's origin. Ours: with the
    // reference beyond the origin's range, the squarest wall marker within it. In the L-shaped
    // room the reference at the start is the east wall's P5, 3.5 m away, and the robot drove
    // 1.7 m toward it (photos 1-20 on seed 14, every one unmapped) before it could found the
    // map, and drove the same way again at the end of the loop to close it on a view of P5
    // from within 2 m (seed 14 ran out of photos 2.1 m from it), while P1 on the south wall
    // beside it was 0.75 m away from the first photo on.
    std::vector<markers::MarkerDetection> near;
    std::vector<size_t> index;
    for (size_t i = 0; i < photo.detections.size(); ++i) {
      if (localise::FloorDistance(photo.detections[i].T_camera_marker) <=
          options_.origin_max_range_m) {
        near.push_back(photo.detections[i]);
        index.push_back(i);
      }
    }
    const bool reference_near =
        photo.reference && std::find(index.begin(), index.end(), *photo.reference) != index.end();
    const std::optional<size_t> squarest = localise::SelectReference(near, options_.reference);
    if (reference_near) {
      photo.origin = photo.reference;
    } else if (squarest) {
      photo.origin = index[*squarest];
    }
    if (photo.origin) {
      T_map_origin_ = localise::OriginAnchor(photo.detections[*photo.origin].T_camera_marker,
                                             options_.camera_mount, photo.pan_rad);
      LOG_INFO("explore: C_g: photo " << photo.number << ": its "
                                      << (reference_near ? "reference " : "nearby wall ")
                                      << "marker is the origin");
    }
  }
  // A candidate pose is accepted when it puts the robot near where dead reckoning says it is,
  // heading roughly the same way (Miss): a marker mistaken for another of the same ID puts the
  // robot a marker spacing away, or turned by a wall's angle.
  // A robot that has not moved since an anchored photo is where that photo put it: a chain
  // through a marker seen with the camera panned would only add that marker's pose error.
  const bool still_anchored =
      !moved_since_localised_ && !recent_.empty() && recent_.back().anchored;
  // Ours (against_map): the origin in view near enough to close the loop on fixes a standing
  // robot afresh. The stop's pose carries the loop's drift: L-room seed 13 looked east from the
  // south-west corner before its last evasion, saw the origin from 0.84 m 30 cm from where the
  // stop's pose put it, kept the pose, and mapped the origin a second time. Eq. 3.4 from it
  // alone: a map fix would not pair it so far off, and from near its pose is read well.
  PhotoRecord origin_probe = photo;
  const bool near_origin = options_.against_map && still_anchored && FindOrigin(origin_probe) &&
                           origin_probe.origin_range_m <= options_.origin_max_range_m;
  photo.source = PoseSource::kNone;
  photo.anchored = false;
  // Dead reckoning's uncertainty, unless a marker fix says better.
  photo.position_sd_m = predicted_position_sd_m_;
  photo.yaw_sd_rad = predicted_yaw_sd_rad_;
  if (near_origin) {
    photo.source = PoseSource::kOrigin;
    photo.T_map_camera = origin_probe.T_map_camera;
    photo.origin_range_m = origin_probe.origin_range_m;
    photo.anchored = true;
    photo.position_sd_m = kMarkerFixPositionSdM;
    photo.yaw_sd_rad = kMarkerFixYawSdRad;
  } else if (still_anchored && (options_.against_map || keep_stop_pose)) {
    // A robot that has not moved since an anchored photo is where that photo put it: a fix
    // through a marker seen with the camera panned would only add that marker's pose error
    // (2-4 degrees of facing from 2 m in a panned photo: 10-15 cm). The origin in view still
    // closes the loop.
    PhotoRecord probe = photo;
    photo.source = FindOrigin(probe) ? PoseSource::kOrigin : PoseSource::kSameStop;
    photo.origin_range_m = probe.origin_range_m;
    photo.T_map_camera = *PredictedCamera(photo.pan_rad);
    photo.anchored = true;
  } else if (FixOnMap(photo)) {
    // The source and the uncertainty are the fix's.
  } else if (FindOrigin(photo)) {
    photo.source = PoseSource::kOrigin;
    photo.anchored = true;
    photo.position_sd_m = first_fix ? kFirstFixPositionSdM : kMarkerFixPositionSdM;
    photo.yaw_sd_rad = first_fix ? kFirstFixYawSdRad : kMarkerFixYawSdRad;
  } else if (!still_anchored && FindChain(photo, /*anchored=*/true)) {
    photo.source = PoseSource::kChained;
    photo.position_sd_m = kMarkerFixPositionSdM;
    photo.yaw_sd_rad = kMarkerFixYawSdRad;
  } else if (!still_anchored && FindChain(photo, /*anchored=*/false)) {
    // A chain from a dead-reckoned photo carries that photo's error on.
    photo.source = PoseSource::kChained;
    photo.position_sd_m = std::max(kMarkerFixPositionSdM, photo.position_sd_m);
    photo.yaw_sd_rad = std::max(kMarkerFixYawSdRad, photo.yaw_sd_rad);
  } else if (predicted_base_) {
    photo.source = moved_since_localised_ ? PoseSource::kPredicted : PoseSource::kSameStop;
    photo.T_map_camera = *PredictedCamera(photo.pan_rad);
    photo.anchored = still_anchored;
  }
  if (!photo.localised()) {
    LOG_WARNING("explore: C_g: photo " << photo.number << " could not be localised");
    return;
  }
  photo.base = localise::BasePose(photo.T_map_camera, options_.camera_mount, photo.pan_rad);
  if (evasion_unmeasured_ && photo.anchored && photo.source != PoseSource::kSameStop &&
      predicted_base_) {
    MeasureEvasion(geometry::WrapAngle(photo.base.yaw - predicted_base_->yaw));
  }
  predicted_base_ = photo.base;
  predicted_position_sd_m_ = photo.position_sd_m;
  predicted_yaw_sd_rad_ = photo.yaw_sd_rad;
  recent_.push_back(photo);
  if (recent_.size() > static_cast<size_t>(options_.chain_photos)) recent_.pop_front();
  moved_since_localised_ = false;
  loop_area_.Add(photo.base.x, photo.base.y);
  // The loop closes on a view of the origin as near as the one that chose it may be: from
  // farther, its facing is read so loosely that the loop's end is tied to its start by little
  // (the L-shaped room: views from 3.6 m, the joint map turned 2.3 degrees about the origin).
  if (photo.source == PoseSource::kOrigin && photo.origin_range_m <= options_.origin_max_range_m &&
      evasions_ >= options_.loop_evasions && loop_area_.Enclosed() >= options_.loop_min_area_m2) {
    loop_closed_ = true;
  }
  LOG_INFO("explore: C_g: photo " << photo.number << " at (" << photo.base.x << ", " << photo.base.y
                                  << ") m, " << photo.base.yaw * kDeg << " deg ("
                                  << PoseSourceName(photo.source)
                                  << (photo.anchored ? "" : ", by dead reckoning") << ")");
}

void Explorer::MeasureEvasion(double heading_error_rad) {
  // The arcs' turn differs from Table 3.4 with the robot, the battery and the floor, and an
  // evasion that turns too far points the robot across the arena at whatever stands there.
  // What the last one turned (the heading error of its prediction, the adjusts since counted in
  // it) scales the arcs' time toward the table's angle, within +-40 %: half way each time, for
  // one measurement also holds the adjusts' error and the arcs' spread.
  evasion_unmeasured_ = false;
  const double turned = options_.evasion_turn_rad + heading_error_rad;
  if (!(turned > 0.0)) return;
  evasion_arc_scale_ =
      std::clamp(evasion_arc_scale_ * std::sqrt(options_.evasion_turn_rad / turned), 0.6, 1.4);
  LOG_INFO("explore: C_g: the evasion turned " << turned * kDeg << " deg; arcs now "
                                               << options_.evasion_arc_s * evasion_arc_scale_
                                               << " s");
}

bool Explorer::UpdateMap() {
  const PhotoRecord photo = photo_;
  return Verify(photo, Emit(photo_)) && SideLook(photo);
}

bool Explorer::SideLook(const PhotoRecord& photo) {
  if (options_.side_look_pan_rad == 0.0 || !photo.localised() || photo.pan_rad != 0.0) return true;
  // A new side after an evasion; along one side, once per side_look_every_m, so that the
  // short steps near the wall ahead do not photograph the same stretch again and again.
  if (side_look_base_ && side_look_evasions_ == evasions_ &&
      std::hypot(photo.base.x - side_look_base_->x, photo.base.y - side_look_base_->y) <
          options_.side_look_every_m) {
    return true;
  }
  side_look_base_ = photo.base;
  side_look_evasions_ = evasions_;
  if (!PanTo(options_.side_look_pan_rad, "C_h (camera pan to the side)")) return false;
  PhotoRecord look;
  if (!Capture(State::kH, robot_.pan().Angle(), look, options_.side_look_retake_empty)) {
    return false;
  }
  Localise(look);
  return Verify(look, Emit(look)) && PanTo(photo.pan_rad, "C_h (camera pan back)");
}

bool Explorer::CheckAhead(Facts& facts) {
  if (photo_.reference && photo_.pan_rad == 0.0) {
    const double distance =
        localise::FloorDistance(photo_.detections[*photo_.reference].T_camera_marker);
    if (distance < options_.evasion_distance_m) {
      facts.too_close = true;
      LOG_INFO("explore: C_k: reference at " << distance << " m: evade");
    }
  }
  for (const markers::MarkerDetection& d : photo_.detections) {
    const Eigen::Vector3d p = InBase(d);
    if (d.id != options_.reference.wall_marker_id &&
        std::abs(p.y()) <= options_.robot_half_width_m + options_.lateral_clearance_m &&
        localise::FloorDistance(d.T_camera_marker) < options_.evasion_distance_m) {
      facts.too_close = true;
      LOG_INFO("explore: C_k: obstacle marker " << d.id << " ahead: evade");
    }
  }
  if (options_.ultrasonic_before_every_advance && !facts.too_close) return CheckRange(facts);
  return true;
}

bool Explorer::Drive(hal::Motion motion, double seconds) {
  error_before_adjust_.reset();
  hal::Status status = robot_.drive().Run(motion, hal::Seconds(seconds));
  if (!status.ok()) return Fail(std::string("motion ") + hal::MotionName(motion), status);
  moved_since_localised_ = true;
  if (motion == hal::Motion::kForward || motion == hal::Motion::kBackward) {
    const double metres = options_.advance_table.AmountFor(seconds);
    straight_since_facing_m_ += motion == hal::Motion::kForward ? metres : -metres;
  } else {
    only_straight_since_facing_ = false;
  }
  ++motions_;
  status = robot_.clock().WaitFor(hal::Seconds(options_.settle_s));
  return status.ok() || Fail("waiting for the robot to settle", status);
}

bool Explorer::OrientationAdjust() {
  const hal::Motion turn =
      orientation_turn_sign_ > 0 ? hal::Motion::kTurnLeft : hal::Motion::kTurnRight;
  if (!Drive(turn, options_.orientation_turn_s)) return false;
  error_before_adjust_ = pending_error_;
  // Dead reckoning with what an adjust turned when it was last measured (CheckOrientation): a
  // few adjusts in a row at the table's angle put the heading off by more than the gates allow.
  if (predicted_base_) {
    const double turned = AdjustTurnRad(orientation_turn_sign_);
    predicted_base_ = *predicted_base_ * geometry::Pose2{0.0, 0.0, orientation_turn_sign_ * turned};
    GrowUncertainty(turned, 0.0);
  }
  return true;
}

bool Explorer::LateralAdjust() {
  const bool left = lateral_turn_sign_ > 0;
  const double sign = left ? 1.0 : -1.0;
  const double angle = options_.turn_table.AmountFor(options_.lateral_turn_s);
  if (!Drive(left ? hal::Motion::kTurnLeft : hal::Motion::kTurnRight, options_.lateral_turn_s)) {
    return false;
  }
  // The step sideways goes where no photo looked: only as far as the ultrasonic allows.
  std::optional<double> range;
  if (!MeasureRange("lateral adjust (ultrasonic)", &range)) return false;
  double seconds = options_.lateral_advance_s;
  if (range) {
    const double room = *range - options_.ultrasonic_threshold_m;
    seconds = std::min(seconds, options_.advance_table.SecondsFor(room));
    if (seconds < options_.advance_table.rows.front().seconds) seconds = 0.0;
    lateral_blocked_ = seconds == 0.0;
    if (seconds < options_.lateral_advance_s) {
      LOG_INFO("explore: C_i: ultrasonic " << *range << " m: lateral step of " << seconds << " s");
    }
  }
  if (seconds > 0.0 && !Drive(hal::Motion::kForward, seconds)) return false;
  if (!Drive(left ? hal::Motion::kTurnRight : hal::Motion::kTurnLeft, options_.lateral_turn_s)) {
    return false;
  }
  if (predicted_base_) {
    predicted_base_ = *predicted_base_ * geometry::Pose2{0.0, 0.0, sign * angle} *
                      Straight(options_.advance_table.AmountFor(seconds)) *
                      geometry::Pose2{0.0, 0.0, -sign * angle};
    GrowUncertainty(angle, options_.advance_table.AmountFor(seconds));
    GrowUncertainty(angle, 0.0);
  }
  return true;
}

bool Explorer::Advance() {
  double seconds = options_.advance_blind_s;
  if (photo_.reference && photo_.pan_rad == 0.0) {
    // Algorithm 1: the longest step that stops short of the evasion distance.
    const double remaining =
        localise::FloorDistance(photo_.detections[*photo_.reference].T_camera_marker) -
        options_.evasion_distance_m;
    seconds = options_.advance_table.LongestStepWithin(remaining);
  }
  if (range_m_) {
    seconds = std::min(seconds, options_.advance_table.LongestStepWithin(
                                    *range_m_ - options_.ultrasonic_threshold_m));
  }
  seconds = std::min(seconds, options_.advance_max_s);
  // Advances that curve (a side slow or dragging) by more than half an adjust turn would end
  // off course by more than the turn that corrects it: one adjust turn against the drift
  // first. It counts in the next drift sample as the turn it was taken for.
  const double drift_rad =
      advance_drift_.RatePerM().value_or(0.0) * options_.advance_table.AmountFor(seconds);
  const int against = drift_rad > 0.0 ? -1 : +1;
  if (std::abs(drift_rad) > 0.5 * AdjustTurnRad(against)) {
    const bool only_straight = only_straight_since_facing_;
    const double turn = against * AdjustTurnRad(against);
    LOG_INFO("explore: C_l: the advance will curve " << drift_rad * kDeg << " deg: turning "
                                                     << turn * kDeg << " deg first");
    if (!Drive(against > 0 ? hal::Motion::kTurnLeft : hal::Motion::kTurnRight,
               options_.orientation_turn_s)) {
      return false;
    }
    only_straight_since_facing_ = only_straight;
    turned_since_facing_rad_ += turn;
    if (predicted_base_) {
      predicted_base_ = *predicted_base_ * geometry::Pose2{0.0, 0.0, turn};
      GrowUncertainty(turn, 0.0);
    }
  }
  if (!Drive(hal::Motion::kForward, seconds)) return false;
  if (predicted_base_) {
    predicted_base_ = *predicted_base_ * Straight(options_.advance_table.AmountFor(seconds));
    GrowUncertainty(0.0, options_.advance_table.AmountFor(seconds));
  }
  return true;
}

bool Explorer::BackOff() {
  std::optional<double> range;
  if (!MeasureRange("back off (ultrasonic)", &range)) return false;
  if (!range || *range >= options_.ultrasonic_back_off_m) return true;
  // Table 3.5 read for the backward motion too: the motors run the same, reversed.
  const double seconds = options_.advance_table.SecondsFor(options_.ultrasonic_back_off_m - *range);
  LOG_INFO("explore: C_m: ultrasonic " << *range << " m: back off " << seconds << " s");
  if (!Drive(hal::Motion::kBackward, seconds)) return false;
  if (predicted_base_) {
    predicted_base_ = *predicted_base_ * Straight(-options_.advance_table.AmountFor(seconds));
    GrowUncertainty(0.0, options_.advance_table.AmountFor(seconds));
  }
  return true;
}

bool Explorer::Evade() {
  // An arc sweeps the robot's outer front corner ahead of its bumper: room first.
  if (!BackOff()) return false;
  // Camera pan to verify (section 3.7.6): look where the robot will face after the turn, from
  // where it stands, so the next photo shares markers with this one.
  if (options_.evasion_look_pan_rad != 0.0 && predicted_base_) {
    if (!PanTo(options_.evasion_look_pan_rad, "C_m (camera pan)")) return false;
    PhotoRecord look_photo;
    if (!Capture(State::kM, robot_.pan().Angle(), look_photo)) return false;
    Localise(look_photo);
    if (!Verify(look_photo, Emit(look_photo))) return false;
    // Ahead and to the look again, each move with a fresh servo error (their new markers are
    // the look's, already verified).
    for (int repeat = 0; repeat < options_.evasion_look_repeats; ++repeat) {
      for (const double pan_rad : {0.0, options_.evasion_look_pan_rad}) {
        if (!PanTo(pan_rad, "C_m (camera pan)")) return false;
        PhotoRecord again;
        if (!Capture(State::kM, robot_.pan().Angle(), again)) return false;
        // The stop's pose, not a fresh fix: on the origin seen from 1.7 m at the last corner
        // each look moved the standing robot by 10-14 cm, and the marker ahead was mapped twice.
        Localise(again, /*keep_stop_pose=*/true);
        // Ahead, the pose of the photo ahead: the look itself may have been fixed afresh on
        // such a far marker.
        if (pan_rad == 0.0 && photo_.localised() && photo_.stop == again.stop) {
          again.base = photo_.base;
          again.T_map_camera = photo_.T_map_camera;
        }
        Emit(again);
      }
    }
    if (!PanTo(0.0, "C_m (camera pan)")) return false;
  }
  for (int arc = 0; arc < options_.evasion_arcs; ++arc) {
    if (!Drive(hal::Motion::kArcLeft, options_.evasion_arc_s * evasion_arc_scale_)) return false;
  }
  ++evasions_;
  // Measured at the first anchored photo after it (Localise), when this one started anchored.
  evasion_unmeasured_ = !recent_.empty() && recent_.back().anchored;
  if (predicted_base_) {
    const Eigen::Isometry3d G = localise::EvasionG(
        options_.evasion_forward_m, options_.evasion_left_m, options_.evasion_turn_rad);
    const Eigen::Isometry3d camera = localise::PredictAfterEvasion(
        localise::CameraPose(*predicted_base_, options_.camera_mount, 0.0), G);
    predicted_base_ = localise::BasePose(camera, options_.camera_mount, 0.0);
    // The arcs swing the robot about a point beside it: a heading error before them moves it.
    predicted_position_sd_m_ =
        std::hypot(predicted_position_sd_m_ + options_.evasion_left_m * predicted_yaw_sd_rad_,
                   options_.evasion_position_sd_m);
    predicted_yaw_sd_rad_ = std::hypot(predicted_yaw_sd_rad_, options_.evasion_yaw_sd_rad);
  }
  LOG_INFO("explore: C_m: evasion " << evasions_ << " done");
  return true;
}

}  // namespace otslam::explore
