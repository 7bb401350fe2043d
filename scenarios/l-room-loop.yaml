# Beyond the thesis: the larger L-shaped room (worlds/l-room.yaml, 4 x 3 m, 19 wall markers, four
# boxes, light falling off toward the east). The robot starts 0.3 m off the south wall near its
# west end, facing east, and explores with the thesis's heuristic: it turns left at each wall, so
# it loops round the lower arm (4 x 1.5 m) and passes the mouth of the upper arm without going
# in. The map is judged on the markers it saw; no extent is expected, the room's being larger
# than the loop.
name: l-room-loop
description: L-shaped room, start south-west facing east, one loop round the lower arm
sim:
  world: ../worlds/l-room.yaml
  robot: ../robots/k0073.yaml
  start: {x: 0.35, y: 0.30, yaw_deg: 0}
  battery: nominal
  seed: 1
# The thesis's exploration (scenarios/explore-thesis.yaml: the keys left out keep the thesis's
# values) with ours for the larger room: localise against the whole map built so far, fused
# with dead reckoning (core/localise/map_fix.h), take the origin only from within 2 m (the
# squarest wall marker within it when the reference is farther: P1 beside the start; and close
# the loop only on a view of it from as near, a near view fixing even a standing robot afresh),
# and widen the map's association gate for far sightings (10 cm plus 0.5 cm per square metre of
# range: 16 cm at 3.5 m), mapping no new marker within twice the gate of a node of its ID (the
# origin, re-seen from 3.6 m 18 cm off at the loop's end, had become a second node); the side
# look of explore-thesis.yaml (the wall the robot follows is on its right); and measure
# what turns and advances really turn only through a reference within 2 m (from 3-4 m the
# facing's noise was learned as a drift, and a counter-turn against it sent seed 1 into a wall);
# and keep the lateral adjust's clearance from the box behind each mapped obstacle marker too
# (0.2 m squares): box b4 shows the robot driving north along the east wall no marker, and its
# corner passed within 0.2-8 cm of the robot on every seed of 1-20 (core/explore/box_clearance.h).
mission:
  type: explore
  explore:
    camera_mount: {forward_m: 0.06, height_m: 0.13, pan_axis_forward_m: 0.06}
    localise: {against_map: true, origin_max_range_m: 2.0, association_gate_per_m2: 0.005,
               new_marker_min_gates: 2}
    side_look: {pan_deg: -60, every_m: 0.2}
    orientation_adjust: {measure_max_range_m: 2.0}
    lateral_adjust: {mapped_box_side_m: 0.20}
    end: {loop_evasions: 4, loop_min_area_m2: 0.5, max_photos: 150, max_seconds: 600}
expect:
  completed: true
  no_collision: true
  min_markers: 10
  max_marker_rms_m: 0.02
  max_marker_error_m: 0.05
