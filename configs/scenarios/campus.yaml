# A 70 x 50 m campus for UAVs and UGVs: buildings of several heights (polygons
# with height_m; a UAV crosses one only flying at least its radius, 0.7 m, above the roof:
# at the 2 m cruise height that is the 1 m shed alone), a no-fly zone over the plaza
# (blocks: aerial: UGVs drive under it), a flower bed (blocks: ground: UAVs fly over it).
# The L-shaped lab is concave. Task locations keep >= 1.5 m from every obstacle that stops
# their robots; the raster and patrol squares are free. The B tasks observe AprilTags on
# the ground (pois).
name: campus
robots:
  - {id: 0, type: alpha, start: [-30, -22]}
  - {id: 1, type: delta, start: [-28, -22]}
  - {id: 2, type: rho, start: [-26, -22]}
  - {id: 3, type: beta, start: [-30, -20]}
  - {id: 4, type: epsilon, start: [-28, -20]}
obstacles:
  - {vertices: [[-25, 5], [-12, 5], [-12, 15], [-25, 15]], height_m: 15, blocks: all}      # library
  - {vertices: [[-5, 8], [8, 8], [8, 18], [-5, 18]], height_m: 8, blocks: all}             # hall
  - {vertices: [[15, -15], [28, -15], [28, 5], [22, 5], [22, -9], [15, -9]], height_m: 25}  # lab (L)
  - {vertices: [[-25, -18], [-14, -18], [-14, -8], [-25, -8]], height_m: 12}               # dorm
  - {vertices: [[0, -14], [4, -14], [4, -11], [0, -11]], height_m: 1, blocks: all}         # shed
  - {vertices: [[-3, -7], [5, -7], [7, -2], [1, 2], [-5, -2]], blocks: aerial}             # no-fly plaza
  - {vertices: [[-10, -3], [-7, -3], [-7, 1], [-10, 1]], blocks: ground}                   # flower bed
tasks:
  - {id: 0, type: B, location: [-8.5, 12], cost: 0, width_m: 2}
  - {id: 1, type: B, location: [11.5, 12], cost: 0, width_m: 2}
  - {id: 2, type: B, location: [-19, 1], cost: 0, width_m: 2}
  - {id: 3, type: B, location: [11, -12], cost: 0, width_m: 2}
  - {id: 4, type: B, location: [-8.5, -1], cost: 0, width_m: 2}
  - {id: 5, type: C, location: [12, 0], cost: 24, side_m: 4, swath_m: 0.8, height_m: 2}
  - {id: 6, type: C, location: [-19, -3], cost: 24, side_m: 4, swath_m: 0.8, height_m: 2}
  - {id: 7, type: D, location: [0, -20], cost: 12, side_m: 3}
  - {id: 8, type: D, location: [-2, 22], cost: 12, side_m: 3}
  - {id: 9, type: A1, location: [18, 8]}
  - {id: 10, type: A1, location: [2, -4]}
  - {id: 11, type: A1, location: [32, -5]}
  - {id: 12, type: A2, location: [32, 10]}
  - {id: 13, type: A2, location: [-8, 22]}
pois:
  - {id: 1, tag_id: 1, position: [-8.5, 12, 0.0], size_m: 0.5, yaw_rad: 0.3}
  - {id: 2, tag_id: 2, position: [11.5, 12, 0.0], size_m: 0.5, yaw_rad: 1.2}
  - {id: 3, tag_id: 3, position: [-19, 1, 0.0], size_m: 0.5, yaw_rad: 2.1}
  - {id: 4, tag_id: 4, position: [11, -12, 0.0], size_m: 0.5, yaw_rad: 4.0}
  - {id: 5, tag_id: 5, position: [-8.5, -1, 0.0], size_m: 0.5, yaw_rad: 5.5}
