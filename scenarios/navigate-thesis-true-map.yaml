# navigate-thesis with the simulated world's own markers as the map (no mapping errors): the
# route planning and following alone, variable against constant advance.
name: navigate-thesis-true-map
description: thesis arena, the world's own markers as the map, south-west to north-east corner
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
    goal: [1.70, 0.90]            # world frame, metres
    compare: [variable, constant]
expect:
  no_collision: true
  goal_within_m: 0.10
