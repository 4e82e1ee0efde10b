# The campus (campus.yaml) with task paths that cross obstacles: a UGV patrol
# whose top edge runs through the flower bed walks around it, and a UAV raster over a 5 m
# kiosk sweeps only the free parts of its lines. The coordinator prices both along those
# paths (allocation c_j and planned usage) and the agents fly them.
name: campus-detours
robots:
  - {id: 0, type: alpha, start: [-19, 25]}
  - {id: 1, type: beta, start: [-12, -6]}
obstacles:
  - {vertices: [[-25, 5], [-12, 5], [-12, 15], [-25, 15]], height_m: 15, blocks: all}      # library
  - {vertices: [[-5, 8], [8, 8], [8, 18], [-5, 18]], height_m: 8, blocks: all}             # hall
  - {vertices: [[15, -15], [28, -15], [28, 5], [22, 5], [22, -9], [15, -9]], height_m: 25}  # lab (L)
  - {vertices: [[-25, -18], [-14, -18], [-14, -8], [-25, -8]], height_m: 12}               # dorm
  - {vertices: [[0, -14], [4, -14], [4, -11], [0, -11]], height_m: 1, blocks: all}         # shed
  - {vertices: [[-3, -7], [5, -7], [7, -2], [1, 2], [-5, -2]], blocks: aerial}             # no-fly plaza
  - {vertices: [[-10, -3], [-7, -3], [-7, 1], [-10, 1]], blocks: ground}                   # flower bed
  - {vertices: [[-20.5, 20.6], [-19.6, 20.6], [-19.6, 21.4], [-20.5, 21.4]], height_m: 5}  # kiosk
tasks:
  # Square (-10.5, -6.5)-(-6.5, -2.5): its top edge y = -2.5 crosses the bed for x in [-10, -7].
  - {id: 0, type: D, location: [-8.5, -4.5], side_m: 4}
  # Square (-21, 18)-(-17, 22), lines every 0.8 m: the kiosk (inflated by the UAV's 0.7 m)
  # takes the left part of the lines y = 20.4, 21.2 and 22 and the left edge above y = 19.9.
  # The centre, where the allocation measures legs to (eq. 3.10), is kept outside it.
  - {id: 1, type: C, location: [-19, 20], side_m: 4, swath_m: 0.8, height_m: 2}
  - {id: 2, type: A1, location: [-12, -1]}
  - {id: 3, type: A2, location: [-15, 23]}
