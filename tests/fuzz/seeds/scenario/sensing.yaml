name: sensing-seed
robots:
  - {id: 0, type: alpha, start: [0, 0]}
tasks:
  - {id: 0, type: B, location: [1, 1], cost: 0, width_m: 2}
sensing:
  model: default
  pose: {position_white_m: 0.01, attitude_white_rad: 0.002, position_bias_m: 0.05, attitude_bias_rad: 0.01, bias_time_s: 20}
  lens: [-0.2, 0.05, 0.001, 0.0]
  exposure_s: 0.01
  image_noise_gray: 4
  exposure_gain_sigma: 0.2
  undistort: false
