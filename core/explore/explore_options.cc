#include "core/explore/explore_options.h"

#include <cmath>

namespace otslam::explore {
namespace {

constexpr double kDeg = M_PI / 180.0;

bool Check(bool ok, const char* what, std::string* error) {
  if (!ok) *error = what;
  return ok;
}

double DegreesOr(const io::YamlField& f, const std::string& key, double fallback_rad) {
  return f.NumberOr(key, fallback_rad / kDeg) * kDeg;
}

}  // namespace

bool ExploreOptions::IsValid(std::string* error) const {
  std::string why;
  if (!advance_table.IsValid(&why) || !turn_table.IsValid(&why)) {
    *error = "motion table: " + why;
    return false;
  }
  if (!map_fix.IsValid(&why)) {
    *error = "localise: " + why;
    return false;
  }
  return Check(camera_mount.height_m > 0.0, "camera_mount.height_m must be positive", error) &&
         Check(reference.tie_rad >= 0.0, "reference.tie_deg must not be negative", error) &&
         Check(orientation_deadband_rad > 0.0 && orientation_turn_s > 0.0,
               "orientation_adjust needs a positive dead band and turn time", error) &&
         Check(lateral_clearance_m >= 0.0 && lateral_turn_s > 0.0 && lateral_advance_s > 0.0 &&
                   lateral_mapped_box_side_m >= 0.0,
               "lateral_adjust needs a clearance, positive times and a box side not negative",
               error) &&
         Check(evasion_distance_m > 0.0 && evasion_arc_s > 0.0 && evasion_arcs >= 1,
               "evasion needs a positive distance, arc time and at least one arc", error) &&
         Check(new_marker_min_gates >= 1.0, "localise.new_marker_min_gates must be at least 1",
               error) &&
         Check(std::abs(evasion_look_pan_rad) <= M_PI / 2.0,
               "evasion.look_pan_deg must be within [-90, 90]", error) &&
         Check(std::abs(side_look_pan_rad) <= M_PI / 2.0,
               "side_look.pan_deg must be within [-90, 90]", error) &&
         Check(side_look_every_m >= 0.0, "side_look.every_m must not be negative", error) &&
         Check(pan_end_margin_rad >= 0.0 && pan_end_margin_rad < M_PI / 4.0,
               "servo.end_margin_deg must be within [0, 45)", error) &&
         Check(settle_s >= 0.0, "settle_s must not be negative", error) &&
         Check(blur_max_edge_px > 0.0, "blur_max_edge_px must be positive", error) &&
         Check(ultrasonic_threshold_m > 0.0, "ultrasonic.threshold_m must be positive", error) &&
         Check(ultrasonic_back_off_m >= 0.0 && ultrasonic_back_off_m < ultrasonic_threshold_m,
               "ultrasonic.back_off_m must be within [0, threshold_m)", error) &&
         Check(advance_max_s > 0.0 && advance_blind_s > 0.0, "advance needs positive step times",
               error) &&
         Check(match_gate_m > 0.0 && origin_gate_m > 0.0, "localise gates must be positive",
               error) &&
         Check(heading_gate_rad > 0.0 && heading_gate_rad <= M_PI,
               "localise.heading_gate_deg must be in (0, 180]", error) &&
         Check(chain_photos >= 1, "localise.chain_photos must be at least 1", error) &&
         Check(advance_sd_per_m >= 0.0 && turn_sd_fraction >= 0.0 && evasion_yaw_sd_rad >= 0.0 &&
                   evasion_position_sd_m >= 0.0,
               "localise: dead reckoning's sigmas must not be negative", error) &&
         Check(loop_evasions >= 1 && max_photos >= 1 && max_seconds > 0.0 &&
                   origin_within_photos >= 1,
               "end needs loop_evasions >= 1, max_photos >= 1, max_seconds > 0 and "
               "origin_within_photos >= 1",
               error);
}

ExploreOptions LoadExploreOptions(const io::YamlField& config) {
  ExploreOptions o;
  config.ExpectOnlyKeys({"camera_mount", "reference", "orientation_adjust", "lateral_adjust",
                         "evasion", "verify", "side_look", "servo", "photo", "ultrasonic",
                         "advance", "turn", "localise", "end"});
  if (auto f = config.Optional("camera_mount")) {
    f->ExpectOnlyKeys({"forward_m", "left_m", "height_m", "pan_axis_forward_m", "tilt_deg"});
    localise::CameraMount& m = o.camera_mount;
    m.forward_m = f->NumberOr("forward_m", m.forward_m);
    m.left_m = f->NumberOr("left_m", m.left_m);
    m.height_m = f->PositiveNumberOr("height_m", m.height_m);
    m.pan_axis_forward_m = f->NumberOr("pan_axis_forward_m", m.pan_axis_forward_m);
    m.tilt_rad = DegreesOr(*f, "tilt_deg", m.tilt_rad);
  }
  if (auto f = config.Optional("reference")) {
    f->ExpectOnlyKeys({"wall_marker_id", "tie_deg"});
    if (auto id = f->Optional("wall_marker_id")) o.reference.wall_marker_id = id->Integer(1, 4);
    o.reference.tie_rad = DegreesOr(*f, "tie_deg", o.reference.tie_rad);
  }
  if (auto f = config.Optional("orientation_adjust")) {
    f->ExpectOnlyKeys({"deadband_deg", "turn_s", "measure_max_range_m"});
    o.orientation_deadband_rad = DegreesOr(*f, "deadband_deg", o.orientation_deadband_rad);
    o.orientation_turn_s = f->PositiveNumberOr("turn_s", o.orientation_turn_s);
    o.turn_measure_max_range_m =
        f->PositiveNumberOr("measure_max_range_m", o.turn_measure_max_range_m);
  }
  if (auto f = config.Optional("lateral_adjust")) {
    f->ExpectOnlyKeys(
        {"clearance_m", "robot_half_width_m", "turn_s", "advance_s", "mapped_box_side_m"});
    o.lateral_clearance_m = f->NonNegativeNumberOr("clearance_m", o.lateral_clearance_m);
    o.robot_half_width_m = f->PositiveNumberOr("robot_half_width_m", o.robot_half_width_m);
    o.lateral_turn_s = f->PositiveNumberOr("turn_s", o.lateral_turn_s);
    o.lateral_advance_s = f->PositiveNumberOr("advance_s", o.lateral_advance_s);
    o.lateral_mapped_box_side_m =
        f->NonNegativeNumberOr("mapped_box_side_m", o.lateral_mapped_box_side_m);
  }
  if (auto f = config.Optional("evasion")) {
    f->ExpectOnlyKeys({"distance_m", "arc_s", "arcs", "forward_m", "left_m", "turn_deg",
                       "look_pan_deg", "look_repeats"});
    o.evasion_distance_m = f->PositiveNumberOr("distance_m", o.evasion_distance_m);
    o.evasion_arc_s = f->PositiveNumberOr("arc_s", o.evasion_arc_s);
    if (auto arcs = f->Optional("arcs")) o.evasion_arcs = arcs->Integer(1, 10);
    o.evasion_forward_m = f->NumberOr("forward_m", o.evasion_forward_m);
    o.evasion_left_m = f->NumberOr("left_m", o.evasion_left_m);
    o.evasion_turn_rad = DegreesOr(*f, "turn_deg", o.evasion_turn_rad);
    if (auto look = f->Optional("look_pan_deg"))
      o.evasion_look_pan_rad = look->Number(-90, 90) * kDeg;
    if (auto n = f->Optional("look_repeats")) o.evasion_look_repeats = n->Integer(0, 10);
  }
  if (auto f = config.Optional("verify")) {
    f->ExpectOnlyKeys({"max_per_stop", "new_in_verifying"});
    if (auto n = f->Optional("max_per_stop")) o.verify_max_per_stop = n->Integer(0, 10);
    o.verify_new_in_verifying = f->BoolOr("new_in_verifying", o.verify_new_in_verifying);
  }
  if (auto f = config.Optional("side_look")) {
    f->ExpectOnlyKeys({"pan_deg", "every_m", "retake_empty"});
    if (auto pan = f->Optional("pan_deg")) o.side_look_pan_rad = pan->Number(-90, 90) * kDeg;
    o.side_look_every_m = f->NonNegativeNumberOr("every_m", o.side_look_every_m);
    o.side_look_retake_empty = f->BoolOr("retake_empty", o.side_look_retake_empty);
  }
  if (auto f = config.Optional("servo")) {
    f->ExpectOnlyKeys({"end_margin_deg"});
    if (auto m = f->Optional("end_margin_deg")) o.pan_end_margin_rad = m->Number(0, 44) * kDeg;
  }
  if (auto f = config.Optional("photo")) {
    f->ExpectOnlyKeys({"settle_s", "retakes", "black_level", "blur_max_edge_px", "retake_empty"});
    if (auto t = f->Optional("settle_s")) o.settle_s = t->Number(0, 5);
    if (auto n = f->Optional("retakes")) o.photo_retakes = n->Integer(0, 10);
    if (auto n = f->Optional("black_level")) o.black_level = n->Integer(0, 255);
    o.blur_max_edge_px = f->PositiveNumberOr("blur_max_edge_px", o.blur_max_edge_px);
    o.retake_empty_photos = f->BoolOr("retake_empty", o.retake_empty_photos);
  }
  if (auto f = config.Optional("ultrasonic")) {
    f->ExpectOnlyKeys({"threshold_m", "before_every_advance", "back_off_m", "confirm_readings"});
    if (auto n = f->Optional("confirm_readings")) o.ultrasonic_confirm_readings = n->Integer(0, 10);
    o.ultrasonic_threshold_m = f->PositiveNumberOr("threshold_m", o.ultrasonic_threshold_m);
    o.ultrasonic_back_off_m = f->NonNegativeNumberOr("back_off_m", o.ultrasonic_back_off_m);
    o.ultrasonic_before_every_advance =
        f->BoolOr("before_every_advance", o.ultrasonic_before_every_advance);
  }
  if (auto f = config.Optional("advance")) {
    f->ExpectOnlyKeys({"max_s", "blind_s", "table_m"});
    o.advance_max_s = f->PositiveNumberOr("max_s", o.advance_max_s);
    o.advance_blind_s = f->PositiveNumberOr("blind_s", o.advance_blind_s);
    if (auto t = f->Optional("table_m")) o.advance_table = ReadMotionTable(*t, 1.0);
  }
  if (auto f = config.Optional("turn")) {
    f->ExpectOnlyKeys({"table_deg"});
    if (auto t = f->Optional("table_deg")) o.turn_table = ReadMotionTable(*t, kDeg);
  }
  if (auto f = config.Optional("localise")) {
    f->ExpectOnlyKeys({"match_gate_m", "origin_gate_m", "heading_gate_deg", "chain_photos",
                       "against_map", "map_max_gate_m", "origin_max_range_m", "advance_sd_per_m",
                       "association_gate_per_m2", "new_marker_min_gates", "turn_sd_fraction",
                       "evasion_yaw_sd_deg", "evasion_position_sd_m"});
    o.match_gate_m = f->PositiveNumberOr("match_gate_m", o.match_gate_m);
    o.origin_gate_m = f->PositiveNumberOr("origin_gate_m", o.origin_gate_m);
    if (auto gate = f->Optional("heading_gate_deg"))
      o.heading_gate_rad = gate->Number(1, 180) * kDeg;
    if (auto n = f->Optional("chain_photos")) o.chain_photos = n->Integer(1, 100);
    o.against_map = f->BoolOr("against_map", o.against_map);
    o.origin_max_range_m = f->PositiveNumberOr("origin_max_range_m", o.origin_max_range_m);
    o.map_fix.max_gate_m = f->PositiveNumberOr("map_max_gate_m", o.map_fix.max_gate_m);
    o.association_gate_per_m2 =
        f->NonNegativeNumberOr("association_gate_per_m2", o.association_gate_per_m2);
    o.new_marker_min_gates = f->PositiveNumberOr("new_marker_min_gates", o.new_marker_min_gates);
    o.advance_sd_per_m = f->NonNegativeNumberOr("advance_sd_per_m", o.advance_sd_per_m);
    o.turn_sd_fraction = f->NonNegativeNumberOr("turn_sd_fraction", o.turn_sd_fraction);
    o.evasion_yaw_sd_rad = DegreesOr(*f, "evasion_yaw_sd_deg", o.evasion_yaw_sd_rad);
    o.evasion_position_sd_m =
        f->NonNegativeNumberOr("evasion_position_sd_m", o.evasion_position_sd_m);
  }
  if (auto f = config.Optional("end")) {
    f->ExpectOnlyKeys(
        {"loop_evasions", "loop_min_area_m2", "max_photos", "max_seconds", "origin_within_photos"});
    if (auto n = f->Optional("loop_evasions")) o.loop_evasions = n->Integer(1, 100);
    o.loop_min_area_m2 = f->NonNegativeNumberOr("loop_min_area_m2", o.loop_min_area_m2);
    if (auto n = f->Optional("max_photos")) o.max_photos = n->Integer(1, 100000);
    if (auto n = f->Optional("origin_within_photos"))
      o.origin_within_photos = n->Integer(1, 100000);
    o.max_seconds = f->PositiveNumberOr("max_seconds", o.max_seconds);
  }
  std::string why;
  if (!o.IsValid(&why)) config.Fail(why);
  return o;
}

}  // namespace otslam::explore
