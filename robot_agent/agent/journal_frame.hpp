#pragma once
// The pieces JournalCodec (journal_record.hpp) encodes and decodes frames with: format 2 of
// an agent journal. Internal to journal_encode.cpp and journal_decode.cpp.
//
// Frame payload: 'S', zigzag(step - (last frame's step + 1)), bits(dt) ^ bits(last dt),
// the record count, the records, the neighbour table (all numbers varints).
// Record: robot index, mask, then what the mask names, in this order: step (zigzag, against
// the frame's), dt (XOR against the frame's), time (XOR against step * dt, as the sim
// computes it), plan (zigzag against the robot's last), end reason, the eight self residuals
// that are not zero (velocity x y z, yaw rate, position x y z, yaw), the neighbours' places
// (when not the robot's last ones), newly done and failed tasks (zigzag id deltas), the
// adopted sequence and raw estimates (fixed width), the POI revision (zigzag against the
// last).
// Table entry: zigzag(id - previous entry's id), mask (residuals not zero: velocity x y z,
// position x y z, yaw, radius, body radius; then the lost and standing flags), residuals.
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "common/geometry/transforms.hpp"
#include "robot_agent/agent/journal_record.hpp"

namespace tcf::agent {
namespace journal_frame {
constexpr std::uint8_t kFrameKind = 'S';
constexpr std::uint64_t kMaxFrameItems = 1u << 20;  // so that a corrupt count fails at once
constexpr int kPredictedIds = 1 << 15;              // table entries predicted from their last
constexpr int kSelfValues = 8;

// Record mask bits past the eight self residuals.
constexpr std::uint32_t kStep = 1u << 8;
constexpr std::uint32_t kDt = 1u << 9;
constexpr std::uint32_t kTime = 1u << 10;
constexpr std::uint32_t kPlan = 1u << 11;
constexpr std::uint32_t kSelfLost = 1u << 12;
constexpr std::uint32_t kCameraFrame = 1u << 13;
constexpr std::uint32_t kFinished = 1u << 14;
constexpr std::uint32_t kEndReason = 1u << 15;
constexpr std::uint32_t kPlaces = 1u << 16;
constexpr std::uint32_t kDone = 1u << 17;
constexpr std::uint32_t kFailed = 1u << 18;
constexpr std::uint32_t kAdopted = 1u << 19;
constexpr std::uint32_t kFrameProcessed = 1u << 20;
constexpr std::uint32_t kSeen = 1u << 21;
constexpr std::uint32_t kRevision = 1u << 22;
constexpr std::uint32_t kRecordBits = (1u << 23) - 1;
// Table entry mask bits past the nine residuals.
constexpr std::uint32_t kLost = 1u << 9;
constexpr std::uint32_t kStanding = 1u << 10;
constexpr std::uint32_t kEntryBits = (1u << 11) - 1;
constexpr int kEntryValues = 9;
// What a table entry of an id not met before is predicted from: a default Neighbour's values.
constexpr std::array<double, kEntryValues> kNoEntry = {0, 0, 0, 0, 0, 0, 0, 0.3, 0.16};
constexpr std::size_t kMaxVarint = 10;

inline std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }
inline double from_bits(std::uint64_t b) { return std::bit_cast<double>(b); }
inline std::uint64_t zigzag(std::int64_t v) {
  return (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
}
inline std::int64_t unzigzag(std::uint64_t v) {
  return static_cast<std::int64_t>((v >> 1) ^ (~(v & 1) + 1));
}
// b - a and a + d wrapping (no overflow whatever a corrupt journal holds).
inline std::int64_t wrapping_diff(std::int64_t b, std::int64_t a) {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(b) - static_cast<std::uint64_t>(a));
}
inline std::int64_t wrapping_add(std::int64_t a, std::int64_t d) {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(a) + static_cast<std::uint64_t>(d));
}

// p + v dt as the sim computes it (eq. A.22), never fused into one multiply-add (the
// volatile product): encoder and decoder must round alike (as trajectory_codec.cpp does).
inline double advance(double p, double v, double dt_s) {
  volatile double moved = v * dt_s;
  return p + moved;
}

// The self values in residual order (velocities first: the positions' predictions use them).
inline void self_values(const motion::RobotState& s, double* v) {
  v[0] = s.velocity_mps.x(), v[1] = s.velocity_mps.y(), v[2] = s.velocity_mps.z();
  v[3] = s.yaw_rate_radps;
  v[4] = s.position_m.x(), v[5] = s.position_m.y(), v[6] = s.position_m.z(), v[7] = s.yaw_rad;
}
inline void set_self(motion::RobotState& s, const double* v) {
  s.velocity_mps = {v[0], v[1], v[2]};
  s.yaw_rate_radps = v[3];
  s.position_m = {v[4], v[5], v[6]};
  s.yaw_rad = v[7];
}
// The predictions of the self values from the robot's last state (the positions' from this
// step's velocities, `now` 0..3).
inline void predicted_self(const motion::RobotState& last, const double* now, double dt_s,
                           double* pred) {
  pred[0] = last.velocity_mps.x();
  pred[1] = last.velocity_mps.y();
  pred[2] = last.velocity_mps.z();
  pred[3] = last.yaw_rate_radps;
  pred[4] = advance(last.position_m.x(), now[0], dt_s);
  pred[5] = advance(last.position_m.y(), now[1], dt_s);
  pred[6] = advance(last.position_m.z(), now[2], dt_s);
  pred[7] = geometry::wrap_angle(advance(last.yaw_rad, now[3], dt_s));
}

inline void entry_values(const Neighbour& n, double* v) {
  v[0] = n.velocity_mps.x(), v[1] = n.velocity_mps.y(), v[2] = n.velocity_mps.z();
  v[3] = n.position_m.x(), v[4] = n.position_m.y(), v[5] = n.position_m.z();
  v[6] = n.yaw_rad, v[7] = n.radius_m, v[8] = n.body_radius_m;
}
inline void set_entry(Neighbour& n, const double* v) {
  n.velocity_mps = {v[0], v[1], v[2]};
  n.position_m = {v[3], v[4], v[5]};
  n.yaw_rad = v[6], n.radius_m = v[7], n.body_radius_m = v[8];
}
}  // namespace journal_frame

// The frame's bytes as they are encoded: a reused string grown ahead (varints straight into
// it, no append per number: the encoding is on the lockstep's critical path).
class FrameSink {
 public:
  explicit FrameSink(std::string& bytes) : bytes_(bytes) {}
  /// Room for `n` more bytes.
  void reserve(std::size_t n) {
    if (bytes_.size() < at_ + n) bytes_.resize(std::max(2 * bytes_.size(), at_ + n));
  }
  void byte(std::uint8_t b) { bytes_[at_++] = static_cast<char>(b); }
  void varint(std::uint64_t v) {
    char* p = bytes_.data() + at_;
    while (v >= 0x80) {
      *p++ = static_cast<char>((v & 0x7f) | 0x80);
      v >>= 7;
    }
    *p++ = static_cast<char>(v);
    at_ = static_cast<std::size_t>(p - bytes_.data());
  }
  void append(std::string_view raw) {
    reserve(raw.size());
    std::memcpy(bytes_.data() + at_, raw.data(), raw.size());
    at_ += raw.size();
  }
  std::string_view bytes() const { return std::string_view(bytes_).substr(0, at_); }

 private:
  std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace tcf::agent
