# One photo in ten comes back black (a covered lens, a failed exposure; thesis-test1
# otherwise): a photo without markers, which the exploration treats as a blind stop.
name: faults-black-photos
description: thesis-test1 with black photos
sim:
  world: ../../worlds/thesis-arena.yaml
  robot: ../../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
faults:
  camera: {black_photo_probability: 0.1}
mission:
  type: explore
  config: ../explore-thesis.yaml
expect:
  completed: true
  no_collision: true
  max_marker_rms_m: 0.02
  max_marker_error_m: 0.05
  max_extent_error: 0.02
