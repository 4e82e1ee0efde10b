name: patrol-corners-blocked
robots: [{id: 0, type: beta, start: [0, 0]}]
tasks:
  # The patrol square (3, -2)-(7, 2) has every corner inside a pillar: only bits of its
  # edges are free, nothing of the square to patrol (its centre and edge middles are free).
  - {id: 0, type: D, location: [5, 0], side_m: 4}
obstacles:
  - {vertices: [[2.5, -2.5], [3.5, -2.5], [3.5, -1.5], [2.5, -1.5]]}
  - {vertices: [[2.5, 1.5], [3.5, 1.5], [3.5, 2.5], [2.5, 2.5]]}
  - {vertices: [[6.5, 1.5], [7.5, 1.5], [7.5, 2.5], [6.5, 2.5]]}
  - {vertices: [[6.5, -2.5], [7.5, -2.5], [7.5, -1.5], [6.5, -1.5]]}
