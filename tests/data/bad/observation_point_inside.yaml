name: observation-point-inside
robots: [{id: 0, type: alpha, start: [0, 0]}]
tasks:
  # Seen from heading 0 the UAV hovers behind the target, inside the 10 m tower at x 6-7.7 (the camera is 0.4 m ahead of the body).
  - {id: 0, type: B, location: [8, 0], cost: 0, width_m: 2, heading_rad: 0}
obstacles:
  - {vertices: [[6, -1], [7.7, -1], [7.7, 1], [6, 1]], height_m: 10}
