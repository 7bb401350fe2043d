# The left wheels rub along something as they turn (a wheel touching the wall the robot runs
# along, a fender bent onto a tyre): 0.6 N of Coulomb friction against their motion, in the
# Box2D model (sim/skid_steer.h, SetScrape; thesis-test1 otherwise). The left side drags: the
# robot curves left on every advance and turns left less, right more. The run must complete
# with its map within the bars. (It does not yet, and collides: docs/reliability.md.)
name: faults-wheel-scrape-hard
description: thesis-test1 with the left wheels scraping hard
sim:
  world: ../../worlds/thesis-arena.yaml
  robot: ../../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
faults:
  drive: {left_scrape_n: 0.6}
mission:
  type: explore
  config: ../explore-thesis.yaml
expect:
  completed: true
  no_collision: true
  max_marker_rms_m: 0.02
  max_marker_error_m: 0.05
  max_extent_error: 0.02
