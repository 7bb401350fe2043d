# Navigation's thresholds, tolerances and motion tables for the simulated K0073
# (core/navigate/navigate_options.h). Any key left out keeps its default. Thesis values are
# marked with their source; the rest are ours.

# The camera on the robot: robots/k0073.yaml (0.06 m ahead of the base, 0.13 m up, the optical
# centre on the pan axis as sim/camera_mount.h places it).
camera_mount: {forward_m: 0.06, pan_axis_forward_m: 0.06, height_m: 0.13}

# Walls and boxes rebuilt from the map's markers (Fig. 4.3's drawing): the arena's boxes are
# 0.20 m (worlds/thesis-arena.yaml).
layout: {wall_marker_id: 1, same_wall_deg: 20, same_wall_offset_m: 0.06, wall_reach_m: 1.0,
         wall_overhang_m: 0.30, box_side_m: 0.20}

# The robot turns in place, so it needs a disc: half the diagonal of its 0.23 x 0.15 m chassis
# (0.137 m), plus a margin for the map's and the motions' errors.
grid: {cell_m: 0.02, robot_radius_m: 0.14, safety_margin_m: 0.03}

plan: {preferred_clearance_m: 0.30, clearance_weight: 2.0, max_leg_m: 1.0}

# The constellation match (core/navigate/relocalise.h).
relocalise: {match_gate_m: 0.15, facing_gate_deg: 40, min_matched: 2, min_margin: 1.0,
             miss_cost: 0.5, expect_max_range_m: 1.2, expect_min_range_m: 0.30,
             expect_facing_deg: 45}

# The pan sweep of the thesis's future work (section 5.1): -90 ... 90 degrees in 30-degree steps.
# Before any advance (on a route or while looking) the ultrasonic must see the advance plus
# range_clearance_m free; no echo counts as free space only when range_readings readings agree
# (the HC-SR04 misses an echo now and then: robots/k0073.yaml, 2 %).
look: {sweep_pans_deg: [-90, -60, -30, 0, 30, 60, 90], sure_matched: 3, max_half_turns: 1,
       max_moves: 3, min_move_m: 0.12, max_move_m: 0.50, range_clearance_m: 0.10,
       range_readings: 3}

# Algorithm 1: arrived within 10 cm; the variable advance takes the longest step of the advance
# table not beyond the remaining distance. The constant advance's 0.2 s is ours. The robot knows
# only its estimate, so it stops when the estimate is within arrive_m - estimate_error_m (7 cm):
# over 20 seeds of navigate-thesis (bench/navigate_sweep, 13 Dec 2026) the estimate was off by a
# median 0.5 cm, 2.3 cm at the 95th percentile, 2.6 cm at most where it stopped at a waypoint
# (5.8 cm at most anywhere, 1 stop in 100 beyond 3 cm). At every stop the pose is re-localised
# among the poses near the tables' prediction only: within track_drift_m plus
# track_drift_fraction of the advance, track_turn_drift_deg plus track_drift_fraction of the
# turn; photos are added (pans outward) until track_sure_matched markers agree
# (core/navigate/route_follower.h).
follow: {advance: variable, constant_advance_s: 0.2, arrive_m: 0.10, estimate_error_m: 0.03,
         heading_tolerance_deg: 6, adapt_gains: true, track_drift_m: 0.06,
         track_turn_drift_deg: 10, track_drift_fraction: 0.3, track_min_matched: 2,
         track_sure_matched: 3, max_steps: 150}

# What the simulated robot's primitives do, measured on it (robots/k0073.yaml as fitted by
# `otslam fit-motion`, nominal battery, open floor, 100 runs per duration from rest, left turns:
# the model is symmetric; `otslam characterize --ground-truth --runs 100 --out DIR`, the means of
# straight.csv and turn.csv). tests/navigate/motion_tables_test.cc checks they still hold. With
# the fitted model they lie close to the thesis's Table 3.5 (advance) and Table 3.3 (turn), as
# they should; a real robot would put its own measured tables here.
tables:
  advance_m: [[0.1, 0.0269], [0.2, 0.0744], [0.3, 0.1296], [0.4, 0.1834], [0.5, 0.2393],
              [0.6, 0.2920], [0.8, 0.4030], [1.0, 0.5111]]
  turn_deg: [[0.1, 6.77], [0.2, 19.09], [0.3, 34.28], [0.4, 50.09], [0.5, 67.02], [0.6, 83.71],
             [0.8, 119.62], [1.0, 155.05]]
