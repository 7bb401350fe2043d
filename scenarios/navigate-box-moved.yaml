# A box moved between mapping and navigation (issue 7): thesis-test1's map has the east box in
# the middle of the arena; here it stands 0.3 m off the south wall, across the path the map
# plans along the south side. The robot must see its marker 2 where the map does not have it,
# report the change, update the map (a new version; map.json is left as it was), replan and
# still reach the north-east corner without touching anything.
name: navigate-box-moved
description: thesis arena with the east box moved south, map of thesis-test1
sim:
  world: ../worlds/thesis-arena-box-moved.yaml
  robot: ../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
mission:
  type: navigate
  navigate:
    config: navigate-sim.yaml
    map: maps/thesis-test1.json
    goal: [1.70, 0.30]
    compare: [variable]
expect:
  no_collision: true
  goal_within_m: 0.10
