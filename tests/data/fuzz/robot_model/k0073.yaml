name: UCTRONICS K0073
chassis:
  length_m: 0.23
  width_m: 0.15
  height_m: 0.12
  mass_kg: 1.1
  yaw_inertia_kgm2: 0.0189275
wheels:
  front_left: [0.065, 0.072]
  rear_left: [-0.065, 0.072]
  front_right: [0.065, -0.072]
  rear_right: [-0.065, -0.072]
motor:
  no_load_speed_mps: 1.57308
  stall_force_n: 4.56265
  reflected_mass_kg: 0.005
  gear_friction_n: 0.704979
  release_brake: 0.335361
  driver_drop_v: 0.464223
  stall_current_a: 1.5
friction:
  longitudinal: 3
  lateral: 0.38312
  slip_smoothing_mps: 0.403375
variation:
  turn:
    duration_sd_s: 0.0149255
    common_speed_sd: 0.0168149
    side_speed_sd: 0.0270544
  arc:
    duration_sd_s: 0.0135863
    common_speed_sd: 0.0192578
    side_speed_sd: 0.0143758
  straight:
    duration_sd_s: 0.0149502
    common_speed_sd: 0.00736215
    side_speed_sd: 0.0102968
battery:
  full_v: 8.4
  empty_v: 6
  nominal_level: 0.475136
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
