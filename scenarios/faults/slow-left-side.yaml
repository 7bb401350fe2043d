# The left side's motors give 90 % of their speed and force (a worn gearbox; thesis-test1
# otherwise): every advance curves left and every turn comes out different from Table 3.3. The
# orientation adjust must keep the robot on its course.
# Today this fails (a disabled test, docs/reliability.md): it completes with no collision, but
# the joint map is 7.6 cm RMS, 10.9 cm largest error.
name: faults-slow-left-side
description: thesis-test1 with a slower left side
sim:
  world: ../../worlds/thesis-arena.yaml
  robot: ../../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
faults:
  drive: {left_speed_factor: 0.9}
mission:
  type: explore
  config: ../explore-thesis.yaml
expect:
  completed: true
  no_collision: true
  max_marker_rms_m: 0.02
  max_marker_error_m: 0.05
  max_extent_error: 0.02
