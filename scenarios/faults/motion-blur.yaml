# One photo in four comes blurred by motion, smeared over 8 pixels in any direction (the robot
# still shaking from its last motion, a long exposure in dim light; thesis-test1 otherwise).
# A blurred marker's edges are soft, its corners less sure: the run must complete with its map
# within the bars (docs/reliability.md).
name: faults-motion-blur
description: thesis-test1 with motion-blurred photos
sim:
  world: ../../worlds/thesis-arena.yaml
  robot: ../../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
faults:
  camera: {blurred_photo_probability: 0.25, blur_length_px: 8}
mission:
  type: explore
  config: ../explore-thesis.yaml
expect:
  completed: true
  no_collision: true
  max_marker_rms_m: 0.02
  max_marker_error_m: 0.05
  max_extent_error: 0.02
