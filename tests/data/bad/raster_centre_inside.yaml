name: raster-centre-inside
robots: [{id: 0, type: alpha, start: [0, 0]}]
tasks:
  # The 6 m search square (7, -3)-(13, 3) is mostly free, but its centre is inside the
  # 10 m tower: the allocation prices and approaches the task there, so it is refused.
  - {id: 0, type: C, location: [10, 0], side_m: 6, swath_m: 0.8, height_m: 2}
obstacles:
  - {vertices: [[9, -1], [11, -1], [11, 1], [9, 1]], height_m: 10}
