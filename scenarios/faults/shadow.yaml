# The edge of a shadow crosses three markers, the left of each at 35 % of the light: P4 (the
# east wall's second), P6 (the north wall's middle) and O3 (the obstacle marker on the west
# box; thesis-test1 otherwise). A marker the detector loses in the shadow may stay out of the
# map; the run must complete with its map within the bars. (With the origin P3 shaded the
# exploration goes astray: docs/reliability.md.)
name: faults-shadow
description: thesis-test1 with shadows over three markers
sim:
  world: ../../worlds/thesis-arena.yaml
  robot: ../../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
faults:
  lighting: {shadow_markers: [P4, P6, O3]}
mission:
  type: explore
  config: ../explore-thesis.yaml
expect:
  completed: true
  no_collision: true
  max_marker_rms_m: 0.02
  max_marker_error_m: 0.05
  max_extent_error: 0.02
