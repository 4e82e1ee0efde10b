# 16T-3R (thesis Appendix A1, Tables A.5 and A.6) with two ground robots beside the UAVs'
# starts: every AprilTag the UAVs localise becomes a type F (activation) task at the fused
# estimate, allocated while the mission runs to a suitable ground robot (Table A.9: F is
# 0.9 for epsilon, 0.7 for tau, 0 for the UAVs). The thesis's future work (Ch. 7).
name: 16T-3R-2UGV
robots:
  - {id: 0, type: alpha, start: [-12, -12]}
  - {id: 1, type: delta, start: [-12, -15]}
  - {id: 2, type: rho, start: [-15, -12]}
  - {id: 3, type: epsilon, start: [-13.5, -13.5]}
  - {id: 4, type: tau, start: [-10.5, -13.5]}
tasks:
  - {id: 0, type: C, location: [-3.32, -3.81], cost: 24, side_m: 4, swath_m: 0.8, height_m: 2}
  - {id: 1, type: C, location: [2.18, 1.01], cost: 24, prerequisites: [0], side_m: 4, swath_m: 0.8, height_m: 2}
  - {id: 2, type: C, location: [4.91, 6], cost: 24, prerequisites: [10], side_m: 4, swath_m: 0.8, height_m: 2}
  - {id: 3, type: C, location: [-2.04, 7.92], cost: 24, side_m: 4, swath_m: 0.8, height_m: 2}
  - {id: 4, type: C, location: [12.52, 4.28], cost: 24, side_m: 4, swath_m: 0.8, height_m: 2}
  - {id: 5, type: B, location: [10.02, -12.01], cost: 0, width_m: 2}
  - {id: 6, type: B, location: [-11.83, 0.489], cost: 0, prerequisites: [4], width_m: 2}
  - {id: 7, type: B, location: [-10.3, 6.5], cost: 0, width_m: 2}
  - {id: 8, type: B, location: [-8, 9.59], cost: 0, width_m: 2}
  - {id: 9, type: B, location: [-4.95, 3.92], cost: 0, prerequisites: [0], width_m: 2}
  - {id: 10, type: B, location: [10.1, 7.2], cost: 0, width_m: 2}
  - {id: 11, type: B, location: [10.51, 0], cost: 0, width_m: 2}
  - {id: 12, type: B, location: [4.4, -3.4], cost: 0, width_m: 2}
  - {id: 13, type: B, location: [1.98, -8.3], cost: 0, width_m: 2}
  - {id: 14, type: B, location: [7.7, -6.4], cost: 0, prerequisites: [5], width_m: 2}
  - {id: 15, type: B, location: [12.56, -9.37], cost: 0, prerequisites: [5], width_m: 2}

# A task of type F at each tag's fused estimate once 3 detections back it (ids 1000 + tag).
poi_tasks: {type: F, min_observations: 3}

# Ground truth of the 30 AprilTag POIs (thesis Table 6.4); the same list as
# configs/pois/16T-3R.yaml, whose header explains the tag codes, sizes and yaws.
pois:
  - {id: 1, tag_id: 1, position: [5.150, 8.107, 0.0], size_m: 0.5, yaw_rad: 0.6458}
  - {id: 2, tag_id: 2, position: [-4.956, 3.953, 0.0], size_m: 0.5, yaw_rad: 1.2915}
  - {id: 3, tag_id: 3, position: [10.287, 7.040, 0.0], size_m: 0.5, yaw_rad: 1.9373}
  - {id: 4, tag_id: 4, position: [-11.835, 0.486, 0.0], size_m: 0.5, yaw_rad: 2.5831}
  - {id: 5, tag_id: 5, position: [-10.611, 6.472, 0.0], size_m: 0.5, yaw_rad: 3.2289}
  - {id: 6, tag_id: 6, position: [-8.020, 9.599, 0.0], size_m: 0.5, yaw_rad: 3.8746}
  - {id: 7, tag_id: 7, position: [-9.529, 6.877, 0.0], size_m: 0.5, yaw_rad: 4.5204}
  - {id: 8, tag_id: 8, position: [10.007, 7.886, 0.0], size_m: 0.5, yaw_rad: 5.1662}
  - {id: 9, tag_id: 9, position: [1.983, -8.319, 0.0], size_m: 0.5, yaw_rad: 5.8119}
  - {id: 10, tag_id: 10, position: [4.386, -3.442, 0.0], size_m: 0.5, yaw_rad: 0.1745}
  - {id: 11, tag_id: 11, position: [-0.411, 8.602, 0.0], size_m: 0.5, yaw_rad: 0.8203}
  - {id: 12, tag_id: 12, position: [10.512, -0.098, 0.0], size_m: 0.5, yaw_rad: 1.4661}
  - {id: 13, tag_id: 13, position: [10.000, -12.000, 0.0], size_m: 0.5, yaw_rad: 2.1118}
  - {id: 14, tag_id: 14, position: [7.733, -6.557, 0.0], size_m: 0.5, yaw_rad: 2.7576}
  - {id: 15, tag_id: 15, position: [3.496, 0.018, 0.0], size_m: 0.5, yaw_rad: 3.4034}
  - {id: 16, tag_id: 16, position: [12.562, -9.375, 0.0], size_m: 0.5, yaw_rad: 4.0492}
  - {id: 17, tag_id: 17, position: [7.696, -7.267, 0.0], size_m: 0.5, yaw_rad: 4.6949}
  - {id: 18, tag_id: 18, position: [1.019, 2.128, 0.0], size_m: 0.5, yaw_rad: 5.3407}
  - {id: 19, tag_id: 19, position: [3.164, 1.916, 0.0], size_m: 0.5, yaw_rad: 5.9865}
  - {id: 20, tag_id: 20, position: [-3.422, 8.525, 0.0], size_m: 0.5, yaw_rad: 0.3491}
  - {id: 21, tag_id: 21, position: [-1.936, 6.925, 0.0], size_m: 0.5, yaw_rad: 0.9948}
  - {id: 22, tag_id: 22, position: [-1.946, -3.613, 0.0], size_m: 0.5, yaw_rad: 1.6406}
  - {id: 23, tag_id: 23, position: [13.294, 3.813, 0.0], size_m: 0.5, yaw_rad: 2.2864}
  - {id: 24, tag_id: 24, position: [5.397, 6.601, 0.0], size_m: 0.5, yaw_rad: 2.9322}
  - {id: 25, tag_id: 25, position: [-4.213, -2.219, 0.0], size_m: 0.5, yaw_rad: 3.5779}
  - {id: 26, tag_id: 26, position: [11.708, 4.217, 0.0], size_m: 0.5, yaw_rad: 4.2237}
  - {id: 27, tag_id: 27, position: [1.303, 0.044, 0.0], size_m: 0.5, yaw_rad: 4.8695}
  - {id: 28, tag_id: 28, position: [4.075, 6.223, 0.0], size_m: 0.5, yaw_rad: 5.5152}
  - {id: 29, tag_id: 29, position: [12.561, 5.161, 0.0], size_m: 0.5, yaw_rad: 6.1610}
  - {id: 30, tag_id: 30, position: [-4.527, -5.099, 0.0], size_m: 0.5, yaw_rad: 0.5236}
