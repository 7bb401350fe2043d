# A lamp's reflection saturates the upper right of the origin marker P3 (straight ahead of the
# start, on the east wall) and of P1, P6 and O2 (thesis-test1 otherwise). No camera reads a
# print through its glare, so the exploration cannot found its map on P3; it must stop safely
# and say why (before the origin limit, the robot wandered and touched the west box:
# docs/reliability.md).
name: faults-origin-glare
description: thesis-test1 with glare over the origin marker and three others
sim:
  world: ../../worlds/thesis-arena.yaml
  robot: ../../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
faults:
  lighting: {glare_markers: [P3, P1, P6, O2]}
mission:
  type: explore
  config: ../explore-thesis.yaml
expect:
  stops_because: "no origin"
  no_collision: true
