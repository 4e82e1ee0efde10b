# Pinhole cameras of the UAVs (thesis 4.3.1, Appendix A4.1). One entry per camera model;
# configs/robot_types.yaml gives each aerial robot type one of them. Keys are those of
# tcf::CameraConfig:
#   width_px, height_px   image size (pixels, > 0); frames are 8-bit gray (mono8)
#   focal_px              focal length f (pixels, > 0), the same on both axes
#   cx_px, cy_px          principal point (C_x, C_y) (pixels; default the image centre).
#                         Pixel (i, j) covers [i, i+1) x [j, j+1), as in the AprilTag library.
#   body_to_link          ^rS_CL = [x y z roll pitch yaw] (m, rad): camera link in the body
#                         frame (x forward, y left, z up), eq. A.24; pitch pi/2 looks down
#   link_to_image         ^CLS_CI (m, rad): link to image frame (x right, y down, z along the
#                         optical axis), eq. A.25; [0 0 0 -pi/2 0 -pi/2] for every camera here
#   period_steps          one frame every this many sim steps (>= 1); 5 = 2 Hz at dt 0.1 s
# pi/2 = 1.5707963267948966, pi/4 = 0.7853981633974483.

# Hector quadcopter downward camera, as in the thesis's Gazebo simulation (Section 6.1.1):
# 640 x 480, 100 deg horizontal field of view (f = 320 / tan(50 deg)), 0.4 m ahead of the
# body origin, looking straight down. Values follow the hector_quadrotor downward-camera
# model; the thesis does not print them.
hector_downward:
  width_px: 640
  height_px: 480
  focal_px: 268.51
  cx_px: 320
  cy_px: 240
  body_to_link: [0.4, 0.0, 0.0, 0.0, 1.5707963267948966, 0.0]
  link_to_image: [0.0, 0.0, 0.0, -1.5707963267948966, 0.0, -1.5707963267948966]
  period_steps: 5

# RB5 drone tracking camera (Appendix A4.1): pose eq. A.24-A.26, tilted pi/4 downwards,
# 87 mm ahead and 1 mm below the body origin. The real lens is a wide fisheye; this is a
# pinhole stand-in of 90 deg horizontal / 74 deg vertical field of view. The thesis's RB5
# replica (Section 6.1.3) gave the Hector this same ^rH_CI.
rb5_tracking:
  width_px: 640
  height_px: 480
  focal_px: 320
  cx_px: 320
  cy_px: 240
  body_to_link: [0.087, 0.0, -0.001, 0.0, 0.7853981633974483, 0.0]
  link_to_image: [0.0, 0.0, 0.0, -1.5707963267948966, 0.0, -1.5707963267948966]
  period_steps: 5

# A generic straight-down camera at the body origin (5 cm below it): 90 deg horizontal
# field of view. For tests and for UAV types without a specific camera.
downward:
  width_px: 640
  height_px: 480
  focal_px: 320
  cx_px: 320
  cy_px: 240
  body_to_link: [0.0, 0.0, -0.05, 0.0, 1.5707963267948966, 0.0]
  link_to_image: [0.0, 0.0, 0.0, -1.5707963267948966, 0.0, -1.5707963267948966]
  period_steps: 5
