# Robot model of the UCTRONICS K0073, fitted by `otslam fit-motion` to the thesis's
# timing tables (Tables 3.3-3.5, core/motion/data/thesis_motion_tables.csv) and its battery
# observation, starting from an earlier fit of this file (2000 evaluations from the first
# hand-set model). Fields: robots/README.md.
# Bar with 20 runs per row: 15 of 30 rows.
name: UCTRONICS K0073
chassis:
  length_m: 0.23
  width_m: 0.15
  height_m: 0.12
  mass_kg: 1.1
  yaw_inertia_kgm2: 0
wheels:
  front_left: [0.065, 0.072]
  rear_left: [-0.065, 0.072]
  front_right: [0.065, -0.072]
  rear_right: [-0.065, -0.072]
motor:
  no_load_speed_mps: 1.6913
  stall_force_n: 3.54821
  reflected_mass_kg: 0.00580367
  gear_friction_n: 0.533785
  release_brake: 0.765089
  driver_drop_v: 0.830365
  stall_current_a: 1.5
friction:
  longitudinal: 3
  lateral: 0.366905
  slip_smoothing_mps: 0.389308
variation:
  duration_sd_s: 0.0132876
  common_speed_sd: 0.0170036
  side_speed_sd: 0.0196646
battery:
  full_v: 8.4
  empty_v: 6
  nominal_level: 0.566956
  low_level: 0.08
  capacity_ah: 2
  idle_current_a: 0.5
drive:
  primitive_duty: 0.5
  max_duration_s: 2
camera:
  height_m: 0.13
  forward_m: 0.06
  pan_min_deg: -90
  pan_max_deg: 90
  pan_speed_deg_s: 300
  pan_settle_s: 0.05
  photo_time_s: 0.25
ultrasonic:
  position_m: [0.11, 0]
  yaw_deg: 0
  cone_deg: 15
  rays: 7
  min_range_m: 0.02
  max_range_m: 4
  noise_sd_m: 0.003
  missed_echo_probability: 0.02
  measure_time_s: 0.06
back_marker:
  id: 1
  side_m: 0.1
  quiet_zone_m: 0.025
  position_m: [-0.03, 0]
physics_step_s: 0.001
