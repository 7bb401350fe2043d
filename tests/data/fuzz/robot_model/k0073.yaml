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
  no_load_speed_mps: 1.25
  stall_force_n: 14
  reflected_mass_kg: 0.1
  gear_friction_n: 1.5
  release_brake: 1.0
  driver_drop_v: 3.3
  stall_current_a: 1.5
friction:
  longitudinal: 1.0
  lateral: 0.36
  slip_smoothing_mps: 0.02
variation:
  duration_sd_s: 0.015
  side_speed_sd: 0.03
battery:
  full_v: 8.4
  empty_v: 6
  nominal_level: 0.55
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
