# One capture in ten brings no frame (the camera times out; thesis-test1 otherwise). The
# exploration takes the photo again (explore-thesis.yaml, photo.retakes) and must complete with
# its map within the bars; were the camera to stay silent, it would stop the motors, keep the
# map it has and say why (scenarios/faults/dead-camera.yaml). Today the photos are retaken and
# every seed completes with no collision, but the map misses the bars on seeds 1 and 3 (a
# disabled test, docs/reliability.md), as thesis-test1 does on seed 1 without the fault.
name: faults-dropped-photos
description: thesis-test1 with photos that never come
sim:
  world: ../../worlds/thesis-arena.yaml
  robot: ../../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
faults:
  camera: {dropped_photo_probability: 0.1}
mission:
  type: explore
  config: ../explore-thesis.yaml
expect:
  completed: true
  no_collision: true
  max_marker_rms_m: 0.02
  max_marker_error_m: 0.05
  max_extent_error: 0.02
