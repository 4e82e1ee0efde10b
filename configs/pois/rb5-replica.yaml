# Ground truth of the 6 AprilTags of the RB5 drone proof of concept (thesis Table 6.5,
# measured by motion capture; z = 0). POI id = the table's Apriltag number, observed in
# that order. tag_id: code n for POI n (not given in the thesis). size_m: 0.2 m markers
# (the printed tags of the small MoCap arena; not given in the thesis). yaw_rad: 0.
pois:
  - {id: 1, tag_id: 1, position: [0.97, -0.10, 0.0], size_m: 0.2, yaw_rad: 0.0}
  - {id: 2, tag_id: 2, position: [-0.38, -1.84, 0.0], size_m: 0.2, yaw_rad: 0.0}
  - {id: 3, tag_id: 3, position: [2.69, 1.75, 0.0], size_m: 0.2, yaw_rad: 0.0}
  - {id: 4, tag_id: 4, position: [3.90, -1.50, 0.0], size_m: 0.2, yaw_rad: 0.0}
  - {id: 5, tag_id: 5, position: [4.10, -0.64, 0.0], size_m: 0.2, yaw_rad: 0.0}
  - {id: 6, tag_id: 6, position: [2.30, -1.20, 0.0], size_m: 0.2, yaw_rad: 0.0}
