# The thesis's second test (section 4.2, Table 4.1 "test 2"): the 2.0 x 1.2 m arena with two
# boxes, the robot starting 0.3 m off the north wall near its east end, facing west. It explores
# counter-clockwise, turning left at each wall, until it sees its origin marker again.
name: thesis-test2
description: thesis arena, start north-east facing west, one loop
sim:
  world: ../worlds/thesis-arena.yaml
  robot: ../robots/k0073.yaml
  start: {x: 1.65, y: 0.90, yaw_deg: 180}
  battery: nominal
  seed: 1
mission:
  type: explore
  config: explore-thesis.yaml
expect:
  completed: true
  no_collision: true
  min_markers: 10
  max_marker_rms_m: 0.02
  max_marker_error_m: 0.05
  max_extent_error: 0.02
