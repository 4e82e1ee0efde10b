#pragma once
// Error of the pose a UAV believes it has when it localises a tag (an onboard estimate such as
// the RB5's visual-inertial odometry, thesis Appendix A6.1). The sim's truth is exact; this is
// what makes the localisation error realistic.
//  - PoseNoise: independent Gaussian errors per frame (the agent's --pose-noise-* flags).
//  - PoseErrorProcess: the scenario's sensing model (PoseErrorModel): a bias that drifts as a
//    first-order Gauss-Markov process, as a VIO estimate wanders, plus white noise per frame.
#include <array>

#include "common/core/rng.hpp"
#include "common/perception/pose6.hpp"
#include "common/scenario/sensing.hpp"

namespace tcf::perception {

struct PoseNoise {
  double position_m = 0.0;  ///< standard deviation of x, y and z (m), >= 0; 0: none
  double angle_rad = 0.0;   ///< standard deviation of roll, pitch and yaw (rad), >= 0; 0: none

  bool enabled() const { return position_m > 0.0 || angle_rad > 0.0; }
};

/// `pose` with one draw of `noise` added (six normal draws from `rng`); `pose` itself, and no
/// draw, when the noise is off.
BodyPose perturbed(BodyPose pose, const PoseNoise& noise, Rng& rng);

/// One UAV's pose error over a mission. Bias b (x, y, z, roll, pitch, yaw) starts as a draw
/// of its steady-state distribution N(0, sigma_b^2) and between frames dt apart becomes
///   b <- a b + sigma_b sqrt(1 - a^2) n,  a = exp(-dt / tau),  n ~ N(0, 1),
/// so it keeps the variance sigma_b^2 and decorrelates over tau; each frame adds white noise.
/// Twelve normal draws per frame from the Rng given (none when the model is off).
class PoseErrorProcess {
 public:
  explicit PoseErrorProcess(const PoseErrorModel& model = {}) : model_(model) {}

  /// The pose believed at time `time_s` (non-decreasing between calls) when the truth is `truth`.
  BodyPose believed(BodyPose truth, double time_s, Rng& rng);

  /// The current bias [x, y, z (m), roll, pitch, yaw (rad)].
  const std::array<double, 6>& bias() const { return bias_; }
  const PoseErrorModel& model() const { return model_; }

 private:
  PoseErrorModel model_;
  std::array<double, 6> bias_{};
  double last_time_s_ = 0.0;
  bool started_ = false;
};

/// The model of the agent's flags, when they are set (white noise only), else the scenario's.
PoseErrorModel pose_error_model(const PoseNoise& flags, const PoseErrorModel& scenario);

}  // namespace tcf::perception
