name: robot-body-overlaps-obstacle
robots:
  - {id: 0, type: beta, start: [1.9, 0]}
tasks: [{id: 0, type: A1, location: [5, 0]}]
obstacles:
  - {vertices: [[2, -1], [3, -1], [3, 1], [2, 1]]}
