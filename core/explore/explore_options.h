// Every threshold and motion time of the exploration (digest sections 6 and 9), with the
// thesis's values as defaults. A mission config file overrides any of them; see
// scenarios/explore-thesis.yaml for the full list with units and sources.
#pragma once

#include <limits>
#include <string>

#include "core/explore/motion_table.h"
#include "core/io/yaml_fields.h"
#include "core/localise/localise.h"
#include "core/localise/map_fix.h"

namespace otslam::explore {

struct ExploreOptions {
  localise::CameraMount camera_mount;
  localise::ReferenceOptions reference;

  // Orientation adjust (section 3.7.4): bang-bang, a short turn in place when the reference
  // marker's facing error exceeds the dead band.
  double orientation_deadband_rad = 6.0 * M_PI / 180.0;
  double orientation_turn_s = 0.1;
  // Ours: what a turn really did (an adjust's, and the drift of straight advances) is measured
  // from the change of the reference's facing between two photos, but only when the reference
  // is within this floor range in both: a facing is read to a degree or so at 2 m and 3-4
  // degrees at 3.5 m, and over a 0.23 m advance such noise reads as a drift of 20-40 degrees a
  // metre (the L-shaped room: a counter-turn of 1.8 degrees against a drift learned from far
  // readings, where the robot turned 8, sent it into the south wall). Infinity: any range.
  double turn_measure_max_range_m = std::numeric_limits<double>::infinity();

  // Lateral adjust (section 3.7.5): keep this clearance from markers beside the path ahead by
  // turning away, advancing and turning back.
  double lateral_clearance_m = 0.10;
  double robot_half_width_m = 0.08;  // markers within it are ahead (evasion), not beside
  double lateral_turn_s = 0.3;
  double lateral_advance_s = 0.3;
  // Ours: with against_map, the box behind each of the map's obstacle markers (a square of this
  // side, its face in the middle of one side) counts as beside the path too, wherever the
  // marker is. A box shows its marker to one side only: in the L-shaped room the robot drives
  // north between the east wall and box b4, whose marked faces look away from it, and passed
  // its corner within 0.2-8 cm on every seed of 1-20 (touching it on two). 0: off (the thesis's).
  double lateral_mapped_box_side_m = 0.0;

  // Evasion (section 3.7.3): when the reference marker (or an obstacle marker ahead) is nearer
  // than this, turn left by arcs; G predicts the camera's displacement.
  double evasion_distance_m = 0.35;
  double evasion_arc_s = 0.5;
  int evasion_arcs = 2;
  double evasion_forward_m = 0.07071;  // the thesis's G, converted (localise::ThesisEvasionG)
  double evasion_left_m = 0.17071;
  double evasion_turn_rad = M_PI / 2.0;
  // Before turning, pan the camera toward where the robot will face and photograph it, so the
  // first photo after the turn shares markers with one taken before it (section 3.7.6). Zero
  // disables the look.
  double evasion_look_pan_rad = M_PI / 2.0;
  // Ours: after the look, pan ahead and back to the look this many times more, a photo at each.
  // When no marker is in both the photo ahead and the look (in the thesis arena none is: the
  // nearest markers on either side of a corner are 53-67 degrees apart seen from the stop, the
  // photo 56 degrees wide), the walls before and after the turn are tied only by the pan
  // between the two photos, and a servo ends each move off its target by an error of its own
  // (an SG90: about a degree); the joint optimisation's pan prior cannot tell it from the map's
  // shape. The repeats, tied to the first two by the markers they share, each with fresh
  // errors, let it average them. Zero: one look (the thesis's way).
  int evasion_look_repeats = 0;

  // Ours: the camera is never panned nearer than this to the servo's end stops (hal::PanRange);
  // a pan beyond is taken at the margin. A servo's move ends off its target either way, except
  // at its stop, where it can only end short: that one-sided error, at every evasion's look,
  // turns each wall after a corner the same way against the one before, and the joint
  // optimisation's pan prior, centred on the commanded angle, takes it for the map's shape.
  // Zero: the whole range.
  double pan_end_margin_rad = 0.0;

  // Camera pan to verify (section 3.7.6): markers the map sees for the first time are
  // photographed again, the camera panned toward them, at most this many per stop.
  int verify_max_per_stop = 2;
  // Ours: markers a verifying photo sees for the first time are verified in turn (within the
  // stop's budget), so a marker at the edge of a verifying photo is not left seen once.
  bool verify_new_in_verifying = true;

  // Ours: at a stop that leads to an advance or an evasion, photograph the side too, the camera
  // panned by this angle (negative: to the right), then verify what it shows like any photo.
  // The robot keeps the wall it follows on its right (it turns left at every wall) about 0.3 m
  // away, and the camera, looking ahead at the wall it drives to, sees the markers on that side
  // wall only from afar and at a slant, if at all: in the thesis arena those in the middle of
  // the long walls were left unmapped or seen once. Zero: no side look (the thesis's way).
  double side_look_pan_rad = 0.0;
  // ... once the robot has driven this far since the last side look (or evaded since).
  double side_look_every_m = 0.2;
  // ... and a side look that shows no marker is taken once more when this and
  // `retake_empty_photos` say so. A side look most often shows a bare wall (thesis-test1, seed
  // 19: 7 of 17), and taking it again finds no marker there.
  bool side_look_retake_empty = true;

  // Ours, not the thesis's: after a motion the robot coasts for about a quarter of a second
  // (simulated K0073), so it waits this long before it photographs or measures. A photo taken
  // while it still turns breaks the assumption that all the photos of one stop share a pose.
  double settle_s = 0.3;
  // Ours: a photo that did not come in time (a dropped frame) or whose brightest pixel is below
  // `black_level` (no light: a camera glitch, a covered lens) is taken again up to this many
  // times; then the camera's error stops the run, and a black photo counts as one that shows
  // nothing.
  int photo_retakes = 2;
  int black_level = 10;
  // Ours: a photo in which a marker's square has an edge wider than this (pixels,
  // markers/edge_sharpness.h) came smeared by motion and is taken again too; after the retakes
  // the smeared markers are left out. Infinity: never.
  double blur_max_edge_px = std::numeric_limits<double>::infinity();
  // Ours: a photo that shows no marker is taken once more (a smear can hide every marker).
  bool retake_empty_photos = false;

  // Ultrasonic check (section 3.5.3, state C_c; section 9).
  double ultrasonic_threshold_m = 0.30;
  bool ultrasonic_before_every_advance = true;
  // Ours, not the thesis's: nearer than this, the robot reverses to this distance before it
  // turns (an arc's outer front corner sweeps about 7 cm ahead of the bumper), and it never
  // drives forward in a lateral adjust without the ultrasonic clearing the step.
  double ultrasonic_back_off_m = 0.12;
  // Ours: a reading nearer than the threshold is measured this many times more and the median
  // taken, so that one phantom echo does not make the robot evade or reverse.
  int ultrasonic_confirm_readings = 2;

  // Advance (section 4.2.1): the longest tabulated step that stops short of the evasion
  // distance, at most `advance_max_s`; `advance_blind_s` when no wall marker is in view.
  MotionTable advance_table = ThesisAdvanceTable();
  MotionTable turn_table = ThesisTurnTable();
  double advance_max_s = 0.5;
  double advance_blind_s = 0.3;

  // Localisation: how far the robot's position found through a marker may lie from where dead
  // reckoning puts it, when the marker is matched with one in a recent photo (chaining) or with
  // the origin; and how far its heading may turn from dead reckoning's. The heading gate is loose
  // (timed turns vary by a few degrees, evasions by up to about 20) but rejects the corner
  // confusion: two wall markers the same distance from a corner put the robot at nearly the
  // same place, a quarter turn apart.
  // Ours: the map's origin is the first reference marker seen from no farther than this; a
  // marker's facing is read to a degree or so at 2 m but 3-4 degrees at 3.5 m, and the origin's
  // error turns the whole map (the L-shaped room's 4 m arm: the first pose 22 cm off). Photos
  // before it are not localised. The thesis takes the first reference, however far. The loop
  // closes only on a view of the origin from as near (Explorer::Localise).
  double origin_max_range_m = std::numeric_limits<double>::infinity();
  double match_gate_m = 0.15;
  double origin_gate_m = 0.25;
  double heading_gate_rad = 45.0 * M_PI / 180.0;
  // Chaining (eq. 3.5-3.6) may go through any of this many recent localised photos, not only
  // the last: after an evasion, the look photos before the turn share markers with the photos
  // after it, and a photo placed by dead reckoning alone is not a good base to chain from.
  int chain_photos = 8;
  // Ours (off in the thesis's config, on in the L-shaped room's, as measured): localise
  // against every confirmed marker of the map in view, fused with dead reckoning
  // (localise/map_fix.h), before the origin and chaining are tried; the thesis's one-marker fixes
  // from 2-4 m away put the robot 10-20 cm off sideways. With it, a photo of the same stop keeps
  // the stop's pose (a fix through a panned view adds that view's facing error), and a photo
  // that leads to an adjust is localised too (after an evasion it is often the one with near
  // markers in view).
  bool against_map = false;
  localise::MapFixOptions map_fix;
  // Ours: the map's association gate grows by this times a sighting's squared range
  // (map::MapOptions::association_gate_per_m2; 0, the thesis's fixed gate, unless a config sets
  // it).
  double association_gate_per_m2 = 0.0;
  // Ours: map::MapOptions::new_marker_min_gates (1, the thesis's, unless a config sets it).
  double new_marker_min_gates = 1.0;
  // Dead reckoning's uncertainty (one sigma), grown by each motion, gates the map's
  // association: metres per metre driven, the fraction of a turn in place, an evasion's
  // heading and position.
  double advance_sd_per_m = 0.10;
  double turn_sd_fraction = 0.25;
  double evasion_yaw_sd_rad = 10.0 * M_PI / 180.0;
  double evasion_position_sd_m = 0.05;

  // End condition: the loop is closed when the origin is seen again after this many evasions;
  // or a budget is spent.
  int loop_evasions = 4;
  // Ours: and only once the localised path since the origin was chosen encloses at least this
  // area (the polygon of the robot's positions, closed back to the first): evasions on the spot
  // or to and fro, one phantom obstacle after another, close no loop round the arena.
  double loop_min_area_m2 = 0.5;
  int max_photos = 300;
  double max_seconds = 900.0;
  // Ours: the run stops when this many photos have not founded the map (no origin chosen). A
  // robot that never finds its origin does not know where it is: it drives by the thesis's
  // blind steps and arcs, and those touch what they pass (a shadow over the origin marker made
  // the exploration circle a box, touching it 68 times). The thesis has no such limit.
  int origin_within_photos = std::numeric_limits<int>::max();

  bool IsValid(std::string* error) const;
};

// Reads the keys present in `config` over the defaults (unknown keys are an error). Throws
// io::InputError naming the file, line and field, also when the result is not IsValid.
ExploreOptions LoadExploreOptions(const io::YamlField& config);

}  // namespace otslam::explore
