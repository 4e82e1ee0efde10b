name: task-unreachable
robots: [{id: 0, type: beta, start: [0, 0]}]
tasks:
  - {id: 0, type: A1, location: [-3, 0]}
  - {id: 1, type: A1, location: [10, 0]}
obstacles:
  # A closed room around the goal of task 1: walls of a 4 x 4 m room at (10, 0).
  - {vertices: [[8, -2], [12, -2], [12, -1.8], [8, -1.8]]}
  - {vertices: [[8, 1.8], [12, 1.8], [12, 2], [8, 2]]}
  - {vertices: [[8, -1.8], [8.2, -1.8], [8.2, 1.8], [8, 1.8]]}
  - {vertices: [[11.8, -1.8], [12, -1.8], [12, 1.8], [11.8, 1.8]]}
