# A larger world for exploration beyond the thesis: an L-shaped room, 4 m x 3 m overall (a 4 m x
# 1.5 m lower arm and a 2 m x 1.5 m upper arm), 19 wall markers with ID 1, four boxes with eight
# obstacle markers, and uneven light (darker toward the east end) as the thesis warns about.
# World frame: origin at the inner south-west corner, x east, y north, z up.
name: l-room

walls:
  # Counter-clockwise. 0 south, 1 east, 2 inner north (faces -y), 3 inner east (faces -x),
  # 4 north, 5 west.
  outline: [[0.0, 0.0], [4.0, 0.0], [4.0, 1.5], [2.0, 1.5], [2.0, 3.0], [0.0, 3.0]]
  height: 0.30
  thickness: 0.02

boxes:
  - {name: b1, size: [0.25, 0.25, 0.30], pose: [1.00, 0.75, 0.0]}
  - {name: b2, size: [0.30, 0.20, 0.25], pose: [2.70, 0.75, 0.3]}
  - {name: b3, size: [0.20, 0.20, 0.25], pose: [1.00, 2.25, 0.0]}
  - {name: b4, size: [0.20, 0.20, 0.25], pose: [3.45, 0.75, -0.5]}

marker_defaults:
  size: 0.10
  quiet_zone: 0.025
  height: 0.13      # the K0073 camera's height (worlds/README.md)

markers:
  - {name: P0, id: 1, wall: 0, along: 0.30}
  - {name: P1, id: 1, wall: 0, along: 1.10}
  - {name: P2, id: 1, wall: 0, along: 2.00}
  - {name: P3, id: 1, wall: 0, along: 2.90}
  - {name: P4, id: 1, wall: 0, along: 3.70}
  - {name: P5, id: 1, wall: 1, along: 0.30}
  - {name: P6, id: 1, wall: 1, along: 1.20}
  - {name: P7, id: 1, wall: 2, along: 0.30}
  - {name: P8, id: 1, wall: 2, along: 1.00}
  - {name: P9, id: 1, wall: 2, along: 1.70}
  - {name: P10, id: 1, wall: 3, along: 0.30}
  - {name: P11, id: 1, wall: 3, along: 1.20}
  - {name: P12, id: 1, wall: 4, along: 0.30}
  - {name: P13, id: 1, wall: 4, along: 1.00}
  - {name: P14, id: 1, wall: 4, along: 1.70}
  - {name: P15, id: 1, wall: 5, along: 0.30}
  - {name: P16, id: 1, wall: 5, along: 1.10}
  - {name: P17, id: 1, wall: 5, along: 1.90}
  - {name: P18, id: 1, wall: 5, along: 2.70}
  - {name: O2a, id: 2, box: b1, face: -x}
  - {name: O3a, id: 3, box: b1, face: +y}
  - {name: O4a, id: 4, box: b2, face: -x}
  - {name: O2b, id: 2, box: b2, face: +x}
  - {name: O3b, id: 3, box: b3, face: -y}
  - {name: O4b, id: 4, box: b3, face: +x}
  - {name: O2c, id: 2, box: b4, face: -x}
  - {name: O3c, id: 3, box: b4, face: +y}

lighting:
  ambient: 0.60
  background: 0.35
  lights:
    - {type: directional, direction: [-0.3, 0.2, -1.0], intensity: 0.30}
    - {type: spot, position: [1.0, 2.2, 2.4], aim: [1.0, 2.2, 0.0], cone: 0.7, softness: 0.4,
       intensity: 1.6}
  # A window at the west end: light falls to 55 % toward the east wall.
  gradient: {from: [0.5, 0.75], to: [4.0, 0.75], gain_from: 1.1, gain_to: 0.55}

textures:
  seed: 4
  floor: {pattern: planks, colour: [0.55, 0.45, 0.34], contrast: 0.15, scale: 0.15}
  walls: {pattern: wood, colour: [0.80, 0.70, 0.52], contrast: 0.15, scale: 0.015}
  boxes: {pattern: cardboard, colour: [0.64, 0.50, 0.34], contrast: 0.08, scale: 0.008}
