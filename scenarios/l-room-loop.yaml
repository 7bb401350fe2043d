# Beyond the thesis: the larger L-shaped room (worlds/l-room.yaml, 4 x 3 m, 19 wall markers, four
# boxes, light falling off toward the east). The robot starts 0.3 m off the south wall near its
# west end, facing east, and explores with the thesis's heuristic: it turns left at each wall, so
# it loops round the lower arm (4 x 1.5 m) and passes the mouth of the upper arm without going
# in. The map is judged on the markers it saw; no extent is expected, the room's being larger
# than the loop.
name: l-room-loop
description: L-shaped room, start south-west facing east, one loop round the lower arm
sim:
  world: ../worlds/l-room.yaml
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
