name: uav-no-fly-zone
robots: [{id: 0, type: alpha, start: [0, 0]}]
tasks:
  # The no-fly zone covers the goal at any height.
  - {id: 0, type: A2, location: [5, 0]}
obstacles:
  - {vertices: [[4, -1], [6, -1], [6, 1], [4, 1]], height_m: 100, blocks: aerial}
