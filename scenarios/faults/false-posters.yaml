# Three marker-like prints hang on the walls (thesis-test1 otherwise), as a lab's walls have
# them: a "play" sign (a black square with a white triangle pointing right, as on a media
# poster) between P0 and P1 on the south wall, and two prints of another order-type marker set
# (a black square and a white triangle from its centre): between the origin P3 and P4 on the
# east wall one whose order type is none of the four (the detector's ID 5), between P6 and P7
# on the north wall one whose six points read as ID 3 but whose triangle is not ID 3's. None of
# them may end up in the map: the run must complete with its map within the bars and no
# spurious marker.
name: faults-false-posters
description: thesis-test1 with marker-like posters on the walls
sim:
  world: ../../worlds/thesis-arena.yaml
  robot: ../../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
faults:
  posters:
    - {shape: play, beside: P1, offset: 0.35}
    - {shape: foreign, beside: P3, offset: -0.30}
    - {shape: lookalike, beside: P6, offset: -0.35}
mission:
  type: explore
  config: ../explore-thesis.yaml
expect:
  completed: true
  no_collision: true
  max_marker_rms_m: 0.02
  max_marker_error_m: 0.05
  max_extent_error: 0.02
