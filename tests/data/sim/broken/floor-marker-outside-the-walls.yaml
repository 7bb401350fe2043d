name: small
walls:
  outline: [[0, 0], [1.0, 0], [1.0, 1.0], [0, 1.0]]
  height: 0.3
markers:
  - {id: 1, wall: 0, along: 0.5, height: 0.13}
  - {id: 2, floor: [0.95, 0.5]}
