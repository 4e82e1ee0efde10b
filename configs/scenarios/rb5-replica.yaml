# Copy of configs/pois/rb5-replica-tasks.yaml with paths relative to this folder.
# RB5 drone proof of concept replica (thesis Section 6.1.3): one UAV performs the 18
# stationary observation tasks of Table A.10 (type B, heading_rad = the table's observation
# angle phi_d), in the table's order (each task has the previous one as prerequisite, so
# any allocation keeps the order), and localises the 6 tags of Table 6.5.
# Not in the thesis, chosen here: observation height h = 1.0 m (the RB5 flew its VIO test
# at 0.75-1.25 m, Table A.21), so with the pi/4 camera tilt r = h tan(alpha) = 1.0 m; the
# start at the RB5's measured VIO-test start (-2.18, 0.04) (Appendix A6.1), facing +x.
# Task ids are the table's order k minus 1. The camera is the RB5 tracking camera
# (configs/cameras.yaml rb5_tracking) on robot type alpha, from rb5-robot-types.yaml.
name: rb5-replica
robot_types: ../pois/rb5-robot-types.yaml
robots:
  - {id: 0, type: alpha, start: [-2.18, 0.04], yaw_rad: 0.0}
tasks:
  - {id: 0, type: B, location: [-0.38, -1.84], cost: 0, height_m: 1.0, heading_rad: 3.14}
  - {id: 1, type: B, location: [-0.38, -1.84], cost: 0, height_m: 1.0, heading_rad: 2.40, prerequisites: [0]}
  - {id: 2, type: B, location: [-0.38, -1.84], cost: 0, height_m: 1.0, heading_rad: 1.57, prerequisites: [1]}
  - {id: 3, type: B, location: [0.97, -0.10], cost: 0, height_m: 1.0, heading_rad: 3.14, prerequisites: [2]}
  - {id: 4, type: B, location: [0.97, -0.10], cost: 0, height_m: 1.0, heading_rad: 2.40, prerequisites: [3]}
  - {id: 5, type: B, location: [0.97, -0.10], cost: 0, height_m: 1.0, heading_rad: 1.57, prerequisites: [4]}
  - {id: 6, type: B, location: [2.69, 1.75], cost: 0, height_m: 1.0, heading_rad: 3.14, prerequisites: [5]}
  - {id: 7, type: B, location: [2.69, 1.75], cost: 0, height_m: 1.0, heading_rad: -2.40, prerequisites: [6]}
  - {id: 8, type: B, location: [2.69, 1.75], cost: 0, height_m: 1.0, heading_rad: -1.57, prerequisites: [7]}
  - {id: 9, type: B, location: [4.10, -0.69], cost: 0, height_m: 1.0, heading_rad: 3.14, prerequisites: [8]}
  - {id: 10, type: B, location: [4.10, -0.69], cost: 0, height_m: 1.0, heading_rad: 2.40, prerequisites: [9]}
  - {id: 11, type: B, location: [4.10, -0.69], cost: 0, height_m: 1.0, heading_rad: 1.57, prerequisites: [10]}
  - {id: 12, type: B, location: [3.90, -1.50], cost: 0, height_m: 1.0, heading_rad: 1.57, prerequisites: [11]}
  - {id: 13, type: B, location: [3.90, -1.50], cost: 0, height_m: 1.0, heading_rad: 2.40, prerequisites: [12]}
  - {id: 14, type: B, location: [3.90, -1.50], cost: 0, height_m: 1.0, heading_rad: 3.14, prerequisites: [13]}
  - {id: 15, type: B, location: [2.30, -1.20], cost: 0, height_m: 1.0, heading_rad: 3.14, prerequisites: [14]}
  - {id: 16, type: B, location: [2.30, -1.20], cost: 0, height_m: 1.0, heading_rad: 2.40, prerequisites: [15]}
  - {id: 17, type: B, location: [2.30, -1.20], cost: 0, height_m: 1.0, heading_rad: 1.57, prerequisites: [16]}
# Ground truth: the 6 tags of Table 6.5 (same as configs/pois/rb5-replica.yaml).
pois:
  - {id: 1, tag_id: 1, position: [0.97, -0.10, 0.0], size_m: 0.2, yaw_rad: 0.0}
  - {id: 2, tag_id: 2, position: [-0.38, -1.84, 0.0], size_m: 0.2, yaw_rad: 0.0}
  - {id: 3, tag_id: 3, position: [2.69, 1.75, 0.0], size_m: 0.2, yaw_rad: 0.0}
  - {id: 4, tag_id: 4, position: [3.90, -1.50, 0.0], size_m: 0.2, yaw_rad: 0.0}
  - {id: 5, tag_id: 5, position: [4.10, -0.64, 0.0], size_m: 0.2, yaw_rad: 0.0}
  - {id: 6, tag_id: 6, position: [2.30, -1.20, 0.0], size_m: 0.2, yaw_rad: 0.0}
