# The thesis's motion characterisation (section 3.6) in the simulator:
#   otslam characterize --backend sim --config scenarios/characterize.yaml
# Only the simulator's section: the robot on an open floor at nominal battery.
sim:
  world: ../worlds/open-floor.yaml
  robot: ../robots/k0073.yaml
  start: {x: 0.0, y: 0.0, yaw_deg: 0}
  battery: nominal
  seed: 1
