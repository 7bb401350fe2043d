# Robot model of the UCTRONICS K0073, fitted by `otslam fit-motion` to the thesis's
# timing tables (Tables 3.3-3.5, core/motion/data/thesis_motion_tables.csv) and its battery
# observation, starting from robots/k0073.yaml (1000 evaluations of the means). Fields: robots/README.md.
# Bar with 30 runs per row: 23 of 30 rows when fitted (rows seeded seed + row); 20 of 30 with
# each row drawing apart (sim::RowSeed, session 16).
name: UCTRONICS K0073
chassis:
  length_m: 0.23
  width_m: 0.15
  height_m: 0.12
  mass_kg: 1.1
  yaw_inertia_kgm2: 0.0196699
wheels:
  front_left: [0.065, 0.072]
  rear_left: [-0.065, 0.072]
  front_right: [0.065, -0.072]
  rear_right: [-0.065, -0.072]
motor:
  no_load_speed_mps: 1.5765
  stall_force_n: 4.81642
  reflected_mass_kg: 0.005
  gear_friction_n: 0.74813
  release_brake: 0.338088
  driver_drop_v: 0.43563
  stall_current_a: 1.5
friction:
  longitudinal: 3
  lateral: 0.38913
  slip_smoothing_mps: 0.38777
variation:
  turn:
    duration_sd_s: 0.0149655
    common_speed_sd: 0.0186969
    side_speed_sd: 0.0241183
  arc:
    duration_sd_s: 0.0136289
    common_speed_sd: 0.0183157
    side_speed_sd: 0.0152592
  straight:
    duration_sd_s: 0.0149462
    common_speed_sd: 0.00739252
    side_speed_sd: 0.0102929
battery:
  full_v: 8.4
  empty_v: 6
  nominal_level: 0.474054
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
