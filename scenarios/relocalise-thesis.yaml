# The kidnapped robot (thesis section 5.1's future work): put down at 10 random poses in the
# thesis arena, it must find itself in thesis-test1's saved map within 5 cm and 5 degrees from at
# least 9 of them, and never be confidently wrong.
name: relocalise-thesis
description: thesis arena, map of thesis-test1, 10 random poses
sim:
  world: ../worlds/thesis-arena.yaml
  robot: ../robots/k0073.yaml
  start: {x: 1.0, y: 0.3, yaw_deg: 0}
  battery: nominal
  seed: 1
mission:
  type: relocalise
  navigate:
    config: navigate-sim.yaml
    map: maps/thesis-test1.json
    poses: 10
    poses_seed: 2022
expect:
  no_collision: true
  min_relocalised: 9
