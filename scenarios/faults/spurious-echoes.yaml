# One ultrasonic reading in ten is an echo from nothing, 5 to 25 cm ahead (cross-talk, a
# cable in the beam; thesis-test1 otherwise): the robot evades walls that are not there.
# Today this fails (a disabled test, docs/reliability.md): the exploration evades on the first
# phantom, ends against a wall, collides 3 times and spends its photo budget.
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
