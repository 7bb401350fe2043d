# The thesis's arena (Fig. 3.1, 3.19, 3.25): 2.0 m x 1.2 m inside, wooden walls 0.3 m high,
# ten wall markers with ID 1 (P0..P9) and two cardboard boxes carrying the obstacle markers 2, 3
# and 4. The thesis gives no exact layout; this one is ours, explained in worlds/README.md.
# World frame: origin at the inner south-west corner, x east along the long side, y north, z up.
name: thesis-arena

walls:
  # Inner outline, counter-clockwise seen from above. Wall k runs from corner k to corner k+1:
  # wall 0 south (faces +y), 1 east (faces -x), 2 north (faces -y), 3 west (faces +x).
  outline: [[0.0, 0.0], [2.0, 0.0], [2.0, 1.2], [0.0, 1.2]]
  height: 0.30
  thickness: 0.02

boxes:
  # 20 cm cubes-ish, 25 cm high, on the long axis: 50 cm from the long walls, 40 cm apart.
  - {name: west-box, size: [0.20, 0.20, 0.25], pose: [0.70, 0.60, 0.0]}
  - {name: east-box, size: [0.20, 0.20, 0.25], pose: [1.30, 0.60, 0.0]}

marker_defaults:
  size: 0.10        # black square's side (thesis: 10 cm)
  quiet_zone: 0.025
  height: 0.13      # centre at the K0073 camera's height above the floor

markers:
  # 'along' is metres from the wall's first corner (see the outline above). Markers 0.3 m from
  # each corner sit straight ahead of a robot driving 0.3 m off the previous wall.
  - {name: P0, id: 1, wall: 0, along: 0.30}
  - {name: P1, id: 1, wall: 0, along: 1.00}
  - {name: P2, id: 1, wall: 0, along: 1.70}
  - {name: P3, id: 1, wall: 1, along: 0.30}
  - {name: P4, id: 1, wall: 1, along: 0.90}
  - {name: P5, id: 1, wall: 2, along: 0.30}
  - {name: P6, id: 1, wall: 2, along: 1.00}
  - {name: P7, id: 1, wall: 2, along: 1.70}
  - {name: P8, id: 1, wall: 3, along: 0.30}
  - {name: P9, id: 1, wall: 3, along: 0.90}
  - {name: O2, id: 2, box: east-box, face: -x}   # faces west: ahead of a robot driving east
  - {name: O3, id: 3, box: west-box, face: +x}   # faces east: ahead of a robot driving west
  - {name: O4, id: 4, box: west-box, face: -y}   # faces the south wall

lighting:
  # Even, diffuse lab light (the thesis needed uniform light for detection).
  ambient: 0.65
  background: 0.40
  lights:
    - {type: directional, direction: [0.2, 0.3, -1.0], intensity: 0.30}
    - {type: spot, position: [1.0, 0.6, 2.2], aim: [1.0, 0.6, 0.0], cone: 0.9, softness: 0.5,
       intensity: 1.4}

textures:
  seed: 2022
  floor: {pattern: tiles, colour: [0.60, 0.58, 0.54], contrast: 0.10, scale: 0.30}
  walls: {pattern: wood, colour: [0.78, 0.64, 0.46], contrast: 0.18, scale: 0.012}
  boxes: {pattern: cardboard, colour: [0.66, 0.52, 0.36], contrast: 0.08, scale: 0.008}
