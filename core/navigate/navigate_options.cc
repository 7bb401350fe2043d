#include "core/navigate/navigate_options.h"

namespace otslam::navigate {

bool NavigateOptions::IsValid(std::string* error) const {
  return layout.IsValid(error) && grid.IsValid(error) && follow.IsValid(error);
}

namespace {

constexpr double kDeg = M_PI / 180.0;

double DegreesOr(const io::YamlField& f, const std::string& key, double fallback_rad) {
  return f.PositiveNumberOr(key, fallback_rad / kDeg) * kDeg;
}

}  // namespace

NavigateOptions LoadNavigateOptions(const io::YamlField& config) {
  NavigateOptions o;
  config.ExpectOnlyKeys(
      {"camera_mount", "layout", "grid", "plan", "relocalise", "look", "follow", "tables"});
  if (auto f = config.Optional("camera_mount")) {
    f->ExpectOnlyKeys({"forward_m", "pan_axis_forward_m", "height_m"});
    localise::CameraMount& m = o.camera_mount;
    m.forward_m = f->NumberOr("forward_m", m.forward_m);
    m.pan_axis_forward_m = f->NumberOr("pan_axis_forward_m", m.pan_axis_forward_m);
    m.height_m = f->PositiveNumberOr("height_m", m.height_m);
  }
  if (auto f = config.Optional("layout")) {
    f->ExpectOnlyKeys({"wall_marker_id", "same_wall_deg", "same_wall_offset_m", "wall_reach_m",
                       "wall_overhang_m", "box_side_m"});
    LayoutOptions& l = o.layout;
    l.wall_marker_id = f->IntegerOr("wall_marker_id", l.wall_marker_id);
    l.same_wall_angle_rad = DegreesOr(*f, "same_wall_deg", l.same_wall_angle_rad);
    l.same_wall_offset_m = f->PositiveNumberOr("same_wall_offset_m", l.same_wall_offset_m);
    l.wall_reach_m = f->PositiveNumberOr("wall_reach_m", l.wall_reach_m);
    l.wall_overhang_m = f->NonNegativeNumberOr("wall_overhang_m", l.wall_overhang_m);
    l.box_side_m = f->PositiveNumberOr("box_side_m", l.box_side_m);
  }
  if (auto f = config.Optional("grid")) {
    f->ExpectOnlyKeys({"cell_m", "robot_radius_m", "safety_margin_m", "border_m"});
    GridOptions& g = o.grid;
    g.cell_m = f->PositiveNumberOr("cell_m", g.cell_m);
    g.robot_radius_m = f->PositiveNumberOr("robot_radius_m", g.robot_radius_m);
    g.safety_margin_m = f->NonNegativeNumberOr("safety_margin_m", g.safety_margin_m);
    g.border_m = f->NonNegativeNumberOr("border_m", g.border_m);
  }
  FollowOptions& fo = o.follow;
  if (auto f = config.Optional("plan")) {
    f->ExpectOnlyKeys({"preferred_clearance_m", "clearance_weight", "max_leg_m"});
    PlanOptions& p = fo.plan;
    p.preferred_clearance_m = f->PositiveNumberOr("preferred_clearance_m", p.preferred_clearance_m);
    p.clearance_weight = f->NonNegativeNumberOr("clearance_weight", p.clearance_weight);
    p.max_leg_m = f->PositiveNumberOr("max_leg_m", p.max_leg_m);
  }
  if (auto f = config.Optional("relocalise")) {
    f->ExpectOnlyKeys({"same_marker_m", "match_gate_m", "facing_gate_deg", "same_pose_m",
                       "same_pose_deg", "min_matched", "min_margin", "miss_cost",
                       "expect_max_range_m", "expect_min_range_m", "expect_facing_deg",
                       "expect_margin_px"});
    RelocaliseOptions& r = fo.look.relocalise;
    r.same_marker_m = f->PositiveNumberOr("same_marker_m", r.same_marker_m);
    r.match_gate_m = f->PositiveNumberOr("match_gate_m", r.match_gate_m);
    r.facing_gate_rad = DegreesOr(*f, "facing_gate_deg", r.facing_gate_rad);
    r.same_pose_m = f->PositiveNumberOr("same_pose_m", r.same_pose_m);
    r.same_pose_rad = DegreesOr(*f, "same_pose_deg", r.same_pose_rad);
    r.min_matched = f->IntegerOr("min_matched", r.min_matched);
    r.min_margin = f->NonNegativeNumberOr("min_margin", r.min_margin);
    r.miss_cost = f->NonNegativeNumberOr("miss_cost", r.miss_cost);
    r.expect_max_range_m = f->PositiveNumberOr("expect_max_range_m", r.expect_max_range_m);
    r.expect_min_range_m = f->NonNegativeNumberOr("expect_min_range_m", r.expect_min_range_m);
    r.expect_facing_rad = DegreesOr(*f, "expect_facing_deg", r.expect_facing_rad);
    r.expect_margin_px = f->NonNegativeNumberOr("expect_margin_px", r.expect_margin_px);
  }
  if (auto f = config.Optional("look")) {
    f->ExpectOnlyKeys({"sweep_pans_deg", "sure_matched", "max_half_turns", "turn_drift_m",
                       "max_moves", "min_move_m", "max_move_m", "move_drift_m", "range_clearance_m",
                       "range_readings"});
    LookOptions& l = fo.look;
    if (auto pans = f->Optional("sweep_pans_deg")) {
      l.sweep_pans_rad.clear();
      for (const io::YamlField& p : pans->Elements())
        l.sweep_pans_rad.push_back(p.Number(-90, 90) * kDeg);
    }
    l.sure_matched = f->IntegerOr("sure_matched", l.sure_matched);
    l.max_half_turns = f->IntegerOr("max_half_turns", l.max_half_turns);
    l.turn_drift_m = f->PositiveNumberOr("turn_drift_m", l.turn_drift_m);
    l.max_moves = f->IntegerOr("max_moves", l.max_moves);
    l.min_move_m = f->PositiveNumberOr("min_move_m", l.min_move_m);
    l.max_move_m = f->PositiveNumberOr("max_move_m", l.max_move_m);
    l.move_drift_m = f->PositiveNumberOr("move_drift_m", l.move_drift_m);
    if (auto c = f->Optional("range_clearance_m")) l.range_clearance_m = c->Number(0.0, 1.0);
    l.range_readings = f->IntegerOr("range_readings", l.range_readings);
  }
  if (auto f = config.Optional("follow")) {
    f->ExpectOnlyKeys({"advance", "constant_advance_s", "arrive_m", "estimate_error_m",
                       "heading_tolerance_deg", "min_turn_s", "adapt_gains", "track_drift_m",
                       "track_turn_drift_deg", "track_drift_fraction", "track_min_matched",
                       "track_sure_matched", "max_steps"});
    if (auto a = f->Optional("advance"))
      fo.advance = a->Choice({"constant", "variable"}) == "constant" ? AdvanceMode::kConstant
                                                                     : AdvanceMode::kVariable;
    fo.constant_advance_s = f->PositiveNumberOr("constant_advance_s", fo.constant_advance_s);
    fo.arrive_m = f->PositiveNumberOr("arrive_m", fo.arrive_m);
    fo.estimate_error_m = f->NonNegativeNumberOr("estimate_error_m", fo.estimate_error_m);
    fo.heading_tolerance_rad = DegreesOr(*f, "heading_tolerance_deg", fo.heading_tolerance_rad);
    fo.min_turn_s = f->PositiveNumberOr("min_turn_s", fo.min_turn_s);
    fo.adapt_gains = f->BoolOr("adapt_gains", fo.adapt_gains);
    fo.track_drift_m = f->PositiveNumberOr("track_drift_m", fo.track_drift_m);
    fo.track_turn_drift_rad = DegreesOr(*f, "track_turn_drift_deg", fo.track_turn_drift_rad);
    if (auto d = f->Optional("track_drift_fraction")) fo.track_drift_fraction = d->Number(0.0, 1.0);
    fo.track_min_matched = f->IntegerOr("track_min_matched", fo.track_min_matched);
    fo.track_sure_matched = f->IntegerOr("track_sure_matched", fo.track_sure_matched);
    fo.max_steps = f->IntegerOr("max_steps", fo.max_steps);
  }
  if (auto f = config.Optional("tables")) {
    f->ExpectOnlyKeys({"advance_m", "turn_deg"});
    if (auto t = f->Optional("advance_m"))
      fo.look.tables.advance = explore::ReadMotionTable(*t, 1.0);
    if (auto t = f->Optional("turn_deg")) fo.look.tables.turn = explore::ReadMotionTable(*t, kDeg);
  }
  std::string error;
  if (!o.IsValid(&error)) config.Fail(error);
  return o;
}

}  // namespace otslam::navigate
