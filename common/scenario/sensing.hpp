#pragma once
// The sensing model of a scenario (its sensing: block): how far what a UAV senses is from the truth
// the sim integrates. `default` models a small real UAV (values and their sources in
// docs/benchmarks/perception.md); `ideal` is the exact pinhole camera at the exact pose.
// The sim applies the lens, blur, noise and exposure when it renders; the agent applies the
// pose error when it localises, and undistorts with the camera's calibration.
#include <array>
#include <string>

namespace tcf {

/// Error of the onboard pose estimate (visual-inertial odometry) per camera frame: a bias
/// that drifts as a first-order Gauss-Markov process (correlation time bias_time_s) plus
/// white noise. Per axis: x, y, z share the position values, roll, pitch, yaw the attitude.
struct PoseErrorModel {
  double position_white_m = 0.0;    ///< white noise, standard deviation per axis (m), >= 0
  double attitude_white_rad = 0.0;  ///< white noise of roll, pitch, yaw (rad), >= 0
  double position_bias_m = 0.0;     ///< steady-state standard deviation of the bias (m), >= 0
  double attitude_bias_rad = 0.0;   ///< the same for roll, pitch, yaw (rad), >= 0
  double bias_time_s = 30.0;        ///< correlation time tau of the bias (s), > 0

  bool enabled() const {
    return position_white_m > 0 || attitude_white_rad > 0 || position_bias_m > 0 ||
           attitude_bias_rad > 0;
  }
  friend bool operator==(const PoseErrorModel&, const PoseErrorModel&) = default;
};

struct SensingModel {
  /// "default", "ideal", or "custom" (a block that changed a value of its base model).
  std::string model = "default";
  PoseErrorModel pose{0.005, 0.001, 0.025, 0.005, 30.0};
  /// Brown-Conrady lens distortion [k1, k2, p1, p2] of every UAV camera (OpenCV's order and
  /// normalised-coordinate convention); the agent undistorts with the same calibration.
  std::array<double, 4> lens{-0.25, 0.07, 0.001, -0.0005};
  double exposure_s = 0.008;         ///< exposure time: motion blur from the UAV's motion, >= 0
  double image_noise_gray = 3.0;     ///< sensor noise, standard deviation (gray levels), >= 0
  double exposure_gain_sigma = 0.1;  ///< per-frame auto-exposure change: gain = exp(N(0, s)), >= 0
  bool undistort = true;             ///< the agent undistorts the detected corners

  /// The exact camera at the exact pose: no error of any kind.
  static SensingModel ideal() {
    SensingModel s;
    s.model = "ideal";
    s.pose = PoseErrorModel{};
    s.lens = {0, 0, 0, 0};
    s.exposure_s = 0.0;
    s.image_noise_gray = 0.0;
    s.exposure_gain_sigma = 0.0;
    return s;
  }
  friend bool operator==(const SensingModel&, const SensingModel&) = default;
};

}  // namespace tcf
