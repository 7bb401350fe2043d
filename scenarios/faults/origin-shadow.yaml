# The edge of a shadow crosses the origin marker P3 (straight ahead of the start, on the east
# wall) and P4, P6 and O3, the left of each at 35 % of the light (thesis-test1 otherwise). The
# detector finds P3's square but not its triangle, so the exploration cannot found its map on
# P3; it must stop safely and say why (before the origin limit, the robot wandered blind and
# touched the boxes up to 68 times: docs/reliability.md).
name: faults-origin-shadow
description: thesis-test1 with a shadow over the origin marker and three others
sim:
  world: ../../worlds/thesis-arena.yaml
  robot: ../../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
faults:
  lighting: {shadow_markers: [P3, P4, P6, O3]}
mission:
  type: explore
  config: ../explore-thesis.yaml
expect:
  stops_because: "no origin"
  no_collision: true
