# A lamp's reflection saturates the upper right of three markers' prints, whatever the view:
# P1 and P6 (the south and north walls' middle ones) and O2 (the obstacle marker on the east
# box; thesis-test1 otherwise). No camera reads a print through its glare: the three may stay
# out of the map, but the detector must not place a marker by a corner the glare has moved,
# and the run must complete with its map within the bars. (With the origin P3 glared instead
# the map cannot span the arena: docs/reliability.md.)
name: faults-glare
description: thesis-test1 with glare over three markers
sim:
  world: ../../worlds/thesis-arena.yaml
  robot: ../../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
faults:
  lighting: {glare_markers: [P1, P6, O2]}
mission:
  type: explore
  config: ../explore-thesis.yaml
expect:
  completed: true
  no_collision: true
  max_marker_rms_m: 0.02
  max_marker_error_m: 0.05
  max_extent_error: 0.02
