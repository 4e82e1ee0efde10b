name: task-inside-obstacle
robots:
  - {id: 0, type: beta, start: [0, 0]}
  - {id: 1, type: alpha, start: [0, 2]}
tasks:
  - {id: 0, type: A1, location: [2.5, 0.5]}
obstacles:
  # A flower bed stops only the UGV, and only the UGV may take an A1 task.
  - {vertices: [[2, -1], [3, -1], [3, 1], [2, 1]], blocks: ground}
