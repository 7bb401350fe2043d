name: small
walls:
  outline: [[0, 0], [1.0, 0], [1.0, 1.0], [0, 1.0]]
  height: 0.3
boxes:
  - {name: a, size: [0.2, 0.2, 0.25], pose: [0.5, 0.5, 0.0]}
markers:
  - {id: 1, wall: 0, along: 0.5, height: 0.13}
  - {id: 2, box: a, face: +x, height: 0.13}
  - {id: 1, wall: 0, along: 0.6, height: 0.15}
