# Half the ultrasonic readings come back with no echo although a wall is in range (a soft
# or slanted surface; thesis-test1 otherwise). The run must complete with its map within the
# bars. In this arena it is the same run as without the fault: the camera starts every evasion
# (35 cm from the reference marker) before the ultrasonic would (30 cm).
name: faults-missed-echoes
description: thesis-test1 with half the echoes lost
sim:
  world: ../../worlds/thesis-arena.yaml
  robot: ../../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
faults:
  ultrasonic: {missed_echo_probability: 0.5}
mission:
  type: explore
  config: ../explore-thesis.yaml
expect:
  completed: true
  no_collision: true
  max_marker_rms_m: 0.02
  max_marker_error_m: 0.05
  max_extent_error: 0.02
