#pragma once
// The compact form of one trajectory step (trajectory.tcft's records, before compression).
// Every number becomes the XOR of its IEEE bits with a prediction from the step before,
// which the decoder makes again, so decoding is exact:
// - a position from the previous position and this step's velocity, p + v dt (eq. A.22),
//   the yaw likewise, wrapped: the sim integrates so, hence the residual is zero for every
//   body it moved, and bits of it otherwise (a UAV clamped at the ground);
// - a velocity from the previous velocity (zero while a robot cruises or waits);
// - ids, tasks, phases from the previous step's.
// The residuals of each column are stored byte plane by byte plane (all low bytes, then
// the next...), so the runs of zeros of small residuals lie together for zstd.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/trajectory/trajectory_step.hpp"

namespace tcf::trajectory {

class StepEncoder {
 public:
  /// dt_s: the sim's step (> 0), the same the decoder is given.
  explicit StepEncoder(double dt_s);
  /// The record of `step` (uncompressed); remembers it as the next step's prediction base.
  std::string encode(const StepRecord& step);
  /// Takes `last` as the step before the next one encoded (a resumed log's last record).
  void prime(const StepRecord& last) { previous_ = last.robots; }

 private:
  double dt_s_;
  std::vector<RobotRecord> previous_;
};

class StepDecoder {
 public:
  explicit StepDecoder(double dt_s);
  /// The step of `record`; throws tcf::InputError naming what is malformed.
  StepRecord decode(std::string_view record);

 private:
  double dt_s_;
  std::vector<RobotRecord> previous_;
};

}  // namespace tcf::trajectory
