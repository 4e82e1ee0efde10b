# Constant parameters per robot type (thesis Table A.2).
#   radius_m            inflated radius the collision avoidance keeps clear (Table A.2)
#   body_radius_m       physical radius, used to judge real collisions
#                       (Wafflebot 281 x 306 mm: 0.16 m, Table A.18; Hector quadcopter ~0.3 m)
#   max_speed_mps       V_max;  max_yaw_rate_radps: omega_max
#   cruise_height_m     flight height of aerial go-to-goal legs
#   camera              a camera of configs/cameras.yaml by name, or inline (tcf::CameraConfig keys)
# alpha, delta, rho are Hector quadcopters (UAVs); beta, epsilon, tau are Wafflebots (UGVs).
alpha:   {radius_m: 0.7, body_radius_m: 0.3, max_speed_mps: 0.5, max_yaw_rate_radps: 2.5, cruise_height_m: 2.0, camera: hector_downward}
delta:   {radius_m: 0.7, body_radius_m: 0.3, max_speed_mps: 0.5, max_yaw_rate_radps: 2.5, cruise_height_m: 2.0, camera: hector_downward}
rho:     {radius_m: 0.7, body_radius_m: 0.3, max_speed_mps: 0.5, max_yaw_rate_radps: 2.5, cruise_height_m: 2.0, camera: hector_downward}
beta:    {radius_m: 0.3, body_radius_m: 0.16, max_speed_mps: 0.26, max_yaw_rate_radps: 1.82}
epsilon: {radius_m: 0.3, body_radius_m: 0.16, max_speed_mps: 0.26, max_yaw_rate_radps: 1.82}
tau:     {radius_m: 0.3, body_radius_m: 0.16, max_speed_mps: 0.26, max_yaw_rate_radps: 1.82}
