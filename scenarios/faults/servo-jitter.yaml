# The pan servo ends each move off its target by 1 degree (standard deviation; a hobby
# servo's dead band and gear play; thesis-test1 otherwise), while the HAL reports the target.
name: faults-servo-jitter
description: thesis-test1 with a jittering pan servo
sim:
  world: ../../worlds/thesis-arena.yaml
  robot: ../../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
faults:
  servo: {jitter_sd_deg: 1.0}
mission:
  type: explore
  config: ../explore-thesis.yaml
expect:
  completed: true
  no_collision: true
  max_marker_rms_m: 0.02
  max_marker_error_m: 0.05
  max_extent_error: 0.02
