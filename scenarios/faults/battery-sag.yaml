# The battery loses 30 % of its charge per minute beyond what the motors draw (a failing
# cell; thesis-test1 otherwise): the timed primitives go shorter as the run goes on.
# It completes with no collision; the map meets the bars on seeds 1 and 3, not on seed 2 (2.3 cm
# RMS, extent 3.1 % off; docs/reliability.md).
name: faults-battery-sag
description: thesis-test1 with a sagging battery
sim:
  world: ../../worlds/thesis-arena.yaml
  robot: ../../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
faults:
  battery: {sag_per_minute: 0.3}
mission:
  type: explore
  config: ../explore-thesis.yaml
expect:
  completed: true
  no_collision: true
  max_marker_rms_m: 0.02
  max_marker_error_m: 0.05
  max_extent_error: 0.02
