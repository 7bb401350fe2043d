# Navigation in the thesis arena with the map thesis-test1's exploration saved (section 4.2.1,
# Fig. 4.1): the robot is put down south-west facing east, finds itself in the map (pan sweep),
# plans a path to the north-east corner on the map's grid and drives it with the variable
# advance (Algorithm 1), then again from the same start with the constant advance.
name: navigate-thesis
description: thesis arena, map of thesis-test1, from the south-west to the north-east corner
sim:
  world: ../worlds/thesis-arena.yaml
  robot: ../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
mission:
  type: navigate
  navigate:
    config: navigate-sim.yaml
    map: maps/thesis-test1.json   # `otslam run thesis-test1.yaml`'s map.json
    goal: [1.70, 0.90]            # world frame, metres
    compare: [variable, constant]
expect:
  no_collision: true
  goal_within_m: 0.10
