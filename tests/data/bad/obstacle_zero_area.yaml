name: obstacle-zero-area
robots: [{id: 0, type: beta, start: [0, 0]}]
tasks: [{id: 0, type: A1, location: [5, 0]}]
obstacles:
  - {vertices: [[2, 2], [3, 3], [4, 4]]}
