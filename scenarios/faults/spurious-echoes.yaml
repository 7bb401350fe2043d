# One ultrasonic reading in ten is an echo from nothing, 5 to 25 cm ahead (cross-talk, a
# cable in the beam; thesis-test1 otherwise): the robot evades walls that are not there.
# A near echo is measured twice more and the median taken (explore-thesis.yaml,
# ultrasonic.confirm_readings), and the loop closes only when the path encloses an area
# (end.loop_min_area_m2): phantom evasions near the origin once closed a false loop (seed 3).
name: faults-spurious-echoes
description: thesis-test1 with made-up near echoes
sim:
  world: ../../worlds/thesis-arena.yaml
  robot: ../../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
faults:
  ultrasonic: {spurious_echo_probability: 0.1, spurious_range_m: [0.05, 0.25]}
mission:
  type: explore
  config: ../explore-thesis.yaml
expect:
  completed: true
  no_collision: true
  max_marker_rms_m: 0.02
  max_marker_error_m: 0.05
  max_extent_error: 0.02
