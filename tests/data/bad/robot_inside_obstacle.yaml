name: robot-inside-obstacle
robots:
  - {id: 0, type: beta, start: [0, 0]}
  - {id: 1, type: tau, start: [2.5, 0]}
tasks: [{id: 0, type: A1, location: [5, 0]}]
obstacles:
  - {vertices: [[2, -1], [3, -1], [3, 1], [2, 1]]}
