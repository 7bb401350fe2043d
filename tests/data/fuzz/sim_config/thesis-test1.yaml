# The thesis's first test (section 4.2, Table 4.1 "test 1"): the 2.0 x 1.2 m arena with two
# boxes, the robot starting 0.3 m off the south wall near its west end, facing east. It explores
# counter-clockwise, turning left at each wall, until it sees its origin marker again.
name: thesis-test1
description: thesis arena, start south-west facing east, one loop
sim:
  world: ../worlds/thesis-arena.yaml
  robot: ../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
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
