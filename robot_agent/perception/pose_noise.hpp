#pragma once
// Error of the pose a UAV believes it has when it localises a tag (an onboard estimate such as
// the RB5's visual-inertial odometry, thesis Appendix A6.1), as independent Gaussian errors per
// frame. The sim's truth is exact; this is what makes the localisation error realistic.
#include "common/core/rng.hpp"
#include "common/perception/pose6.hpp"

namespace tcf::perception {

struct PoseNoise {
  double position_m = 0.0;  ///< standard deviation of x, y and z (m), >= 0; 0: none
  double angle_rad = 0.0;   ///< standard deviation of roll, pitch and yaw (rad), >= 0; 0: none

  bool enabled() const { return position_m > 0.0 || angle_rad > 0.0; }
};

/// `pose` with one draw of `noise` added (six normal draws from `rng`); `pose` itself, and no
/// draw, when the noise is off.
BodyPose perturbed(BodyPose pose, const PoseNoise& noise, Rng& rng);

}  // namespace tcf::perception
