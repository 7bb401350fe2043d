# The camera never brings a frame (every capture times out; thesis-test1 otherwise). The
# exploration cannot go on blind: after its retakes it must stop the motors, keep the map it
# has and say why.
name: faults-dead-camera
description: thesis-test1 with a camera that never answers
sim:
  world: ../../worlds/thesis-arena.yaml
  robot: ../../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
faults:
  camera: {dropped_photo_probability: 1.0}
mission:
  type: explore
  config: ../explore-thesis.yaml
expect:
  stops_because: "camera"
  no_collision: true
