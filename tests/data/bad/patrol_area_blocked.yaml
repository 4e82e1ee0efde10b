name: patrol-area-blocked
robots: [{id: 0, type: beta, start: [0, 0]}]
tasks:
  # The whole patrol square (5.75, 1.75)-(6.75, 2.75) is inside the wall: no free part to
  # patrol (a square only partly blocked goes around the wall and is accepted).
  - {id: 0, type: D, location: [6.25, 2.25], side_m: 1}
obstacles:
  - {vertices: [[5.5, 1.5], [7, 1.5], [7, 3], [5.5, 3]]}
