# Robot types for the RB5 replica (configs/pois/rb5-replica-tasks.yaml): the constants of
# configs/robot_types.yaml (Table A.2), with the RB5 tracking camera of eq. A.24-A.26
# (configs/cameras.yaml rb5_tracking) on the aerial types. cruise_height_m 1.0: the RB5
# flew at 0.75-1.25 m in the MoCap arena (Table A.21).
alpha:
  radius_m: 0.7
  body_radius_m: 0.3
  max_speed_mps: 0.5
  max_yaw_rate_radps: 2.5
  cruise_height_m: 1.0
  camera: &rb5_tracking
    width_px: 640
    height_px: 480
    focal_px: 320
    cx_px: 320
    cy_px: 240
    body_to_link: [0.087, 0.0, -0.001, 0.0, 0.7853981633974483, 0.0]
    link_to_image: [0.0, 0.0, 0.0, -1.5707963267948966, 0.0, -1.5707963267948966]
    period_steps: 5
delta: {radius_m: 0.7, body_radius_m: 0.3, max_speed_mps: 0.5, max_yaw_rate_radps: 2.5, cruise_height_m: 1.0, camera: *rb5_tracking}
rho: {radius_m: 0.7, body_radius_m: 0.3, max_speed_mps: 0.5, max_yaw_rate_radps: 2.5, cruise_height_m: 1.0, camera: *rb5_tracking}
beta:    {radius_m: 0.3, body_radius_m: 0.16, max_speed_mps: 0.26, max_yaw_rate_radps: 1.82}
epsilon: {radius_m: 0.3, body_radius_m: 0.16, max_speed_mps: 0.26, max_yaw_rate_radps: 1.82}
tau:     {radius_m: 0.3, body_radius_m: 0.16, max_speed_mps: 0.26, max_yaw_rate_radps: 1.82}
