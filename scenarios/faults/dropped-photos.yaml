# One capture in twenty brings no frame (the camera times out; thesis-test1 otherwise). The
# exploration cannot go on blind: it must stop the motors, keep the map it has and say why.
name: faults-dropped-photos
description: thesis-test1 with photos that never come
sim:
  world: ../../worlds/thesis-arena.yaml
  robot: ../../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
faults:
  camera: {dropped_photo_probability: 0.05}
mission:
  type: explore
  config: ../explore-thesis.yaml
expect:
  stops_because: "camera"
  no_collision: true
