# The exploration's thresholds and motion times: the thesis's values (thesis-digest sections
# 4, 6 and 9; thesis sections 3.6, 3.7, 4.1), in SI units with the unit in each key's name.
# Any key left out keeps this value (core/explore/explore_options.h).

# Where the camera sits on the robot: must match the robot model (robots/k0073.yaml, camera:
# 0.13 m above the floor, 0.06 m ahead of the base origin, the optical centre on the pan axis).
camera_mount: {forward_m: 0.06, height_m: 0.13, pan_axis_forward_m: 0.06}

# Reference marker (section 3.7.1): the squarest wall marker (ID 1), ties by distance.
reference: {wall_marker_id: 1, tie_deg: 2}

# Orientation adjust (section 3.7.4): bang-bang, no action within 6 degrees, else a 0.1 s turn.
# Ours: what an adjust turn and the advances really turn is measured from the reference's
# facing; measure_max_range_m (left out here: any range) limits that to near references
# (scenarios/l-room-loop.yaml: 2 m).
orientation_adjust: {deadband_deg: 6, turn_s: 0.1}

# Lateral adjust (section 3.7.5): keep 10 cm from markers beside the path (turn away, advance,
# turn back). The robot is 0.15 m wide (robots/k0073.yaml). Ours, left out here (0: off):
# mapped_box_side_m keeps the clearance from the box behind each mapped obstacle marker too
# (core/explore/box_clearance.h; scenarios/l-room-loop.yaml: 0.20).
lateral_adjust: {clearance_m: 0.10, robot_half_width_m: 0.08, turn_s: 0.3, advance_s: 0.3}

# Evasion (section 3.7.3): closer than 35 cm to the reference, turn left 90 degrees as two arc
# turns of 0.5 s (Table 3.4: 46.19 deg each). G: the camera moves 7.071 cm forward and 17.071 cm
# left while turning 90 degrees. Before turning, the camera pans 90 degrees left to photograph
# what the robot will face (section 3.7.6), so the next photo can be chained to it (85 degrees
# with the servo's end margin below). Ours: look_repeats, the camera pans ahead and back to
# the look 2 times more, a photo each time: no marker is in both the photo ahead and the look
# (in the thesis arena the nearest two on either side of the corner are 53-67 degrees apart
# seen from the stop, the photo 56 degrees wide), so the walls on either side are tied only by
# the pan between the two photos, which a servo misses by its own error at each move (an SG90:
# about a degree); 3 of each, tied to each other by the markers they share, average it
# (servo-jitter, seeds 1-10: 9 of 10 with 2 or 3 repeats, 7 with 1; docs/reliability.md).
evasion:
  distance_m: 0.35
  arc_s: 0.5
  arcs: 2
  forward_m: 0.07071
  left_m: 0.17071
  turn_deg: 90
  look_pan_deg: 90
  look_repeats: 2

# Camera pan to verify (section 3.7.6): a marker seen for the first time is photographed again
# with the camera panned toward it, so the map can confirm it (seen twice, section 3.8).
verify: {max_per_stop: 2}

# Ours: a photo of the side the robot keeps on its right (it turns left at every wall, about
# 0.3 m from the wall it follows), the camera panned 60 degrees right, at a stop that leads to an
# advance or an evasion once the robot has driven every_m since the last one (or evaded since);
# its new markers are verified as above. Looking ahead only, the markers in the middle of the
# long walls were seen from afar at a slant or not at all (thesis-test2: 9 markers on 6 of 20
# seeds). A side look that shows no marker is not taken again (retake_empty: false; photo's
# retake_empty below): it most often shows a bare wall (thesis-test1 seed 19: 7 of 17), and
# the retake found no marker on any of them.
side_look: {pan_deg: -60, every_m: 0.2, retake_empty: false}

# Ours: the camera is panned no nearer than this to the servo's end stops (the K0073: +-90
# degrees); a servo sent to its stop ends only short of it, a one-sided error that the joint
# optimisation's pan prior would take for the map's shape.
servo: {end_margin_deg: 5}

# Ours: seconds to wait after every motion before a photo or an echo (the robot coasts for
# about a quarter of a second once its motors stop; all photos of one stop must share a pose);
# a photo that did not come or saw no light (brightest pixel below black_level) is taken
# again, at most `retakes` times; so is one smeared by motion, in which a marker's square has an
# edge wider than blur_max_edge_px (sharp: 1.8-2.5 px; an 8 px smear: 6.2-8.9 px, measured on
# the motion-blur scenario), and after the retakes its smeared markers are left out; a photo
# that shows no marker is taken once more (retake_empty: a smear can hide every marker).
photo: {settle_s: 0.3, retakes: 2, black_level: 10, blur_max_edge_px: 4, retake_empty: true}

# Ultrasonic check (state C_c; section 9): evade below 30 cm. Ours: below back_off_m, reverse
# to it before an evasion's arcs; a lateral adjust steps only as far as the ultrasonic allows;
# a reading below the threshold is measured confirm_readings times more and the median taken.
ultrasonic: {threshold_m: 0.30, before_every_advance: true, back_off_m: 0.12, confirm_readings: 2}

# Advance (section 4.2.1): the longest step of Table 3.5 that stops short of the evasion
# distance, at most 0.5 s; 0.3 s when no wall marker is in view.
advance:
  max_s: 0.5
  blind_s: 0.3
  table_m: [[0.1, 0.0325], [0.2, 0.0775], [0.3, 0.131], [0.4, 0.188], [0.5, 0.234],
            [0.6, 0.291], [0.7, 0.3495], [0.8, 0.400], [0.9, 0.4495], [1.0, 0.499]]

# Turn in place (Table 3.3), to predict the orientation and lateral adjusts.
turn:
  table_deg: [[0.1, 8.41], [0.2, 20.72], [0.3, 37.06], [0.4, 51.11], [0.5, 70.00],
              [0.6, 90.19], [0.7, 105.96], [0.8, 110.65], [0.9, 129.88], [1.0, 148.88]]

# Matching a detection to a recent localised photo's markers (chaining, eq. 3.5-3.6; any of the
# last chain_photos, those anchored on a marker fix first) and to the origin (eq. 3.4), by the
# predicted global position and, loosely, heading. Ours: the thesis does not say. Ours, off
# here (the thesis arena's 20-seed sweep is worse with it): against_map localises against the
# whole map (core/localise/map_fix.h); origin_max_range_m (here unlimited) takes the origin,
# and closes the loop on it, only from near. scenarios/l-room-loop.yaml turns both on.
localise: {match_gate_m: 0.15, origin_gate_m: 0.25, heading_gate_deg: 45, chain_photos: 8,
           against_map: false}
# (Ours, also: association_gate_per_m2, left out here, widens the map's 10 cm association gate
# by that times a sighting's squared range; new_marker_min_gates, left out here (1), maps no new
# marker within that many gates of a node of its ID. With origin_max_range_m finite, a first
# reference beyond it leaves the origin to the squarest wall marker within it.)

# The end: the origin seen again after 4 evasions closes the loop around the arena (ours: once
# the path since the origin was chosen encloses at least loop_min_area_m2); budgets. Ours:
# origin_within_photos stops a run whose first 10 photos chose no origin (in the thesis arena
# the first photo does; with the origin marker in glare or shadow the robot wandered blind and
# touched the boxes from photo 15 on: docs/reliability.md).
end: {loop_evasions: 4, loop_min_area_m2: 0.5, max_photos: 150, max_seconds: 600,
      origin_within_photos: 10}
