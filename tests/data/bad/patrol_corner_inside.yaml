name: patrol-corner-inside
robots: [{id: 0, type: beta, start: [0, 0]}]
tasks:
  # The patrol square's corner (6, 2) is inside the wall.
  - {id: 0, type: D, location: [5, 1], side_m: 2}
obstacles:
  - {vertices: [[5.5, 1.5], [7, 1.5], [7, 3], [5.5, 3]]}
