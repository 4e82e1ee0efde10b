// JournalCodec (journal_record.hpp): the frames of an agent journal, format 2.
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
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "common/geometry/transforms.hpp"
#include "robot_agent/agent/journal_record.hpp"

namespace tcf::agent {
namespace {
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

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }
double from_bits(std::uint64_t b) { return std::bit_cast<double>(b); }
std::uint64_t zigzag(std::int64_t v) {
  return (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
}
std::int64_t unzigzag(std::uint64_t v) {
  return static_cast<std::int64_t>((v >> 1) ^ (~(v & 1) + 1));
}
// b - a and a + d wrapping (no overflow whatever a corrupt journal holds).
std::int64_t wrapping_diff(std::int64_t b, std::int64_t a) {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(b) - static_cast<std::uint64_t>(a));
}
std::int64_t wrapping_add(std::int64_t a, std::int64_t d) {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(a) + static_cast<std::uint64_t>(d));
}
int to_int(std::int64_t v, const char* what) {
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    throw std::runtime_error(fmt::format("{} {} out of range", what, v));
  }
  return static_cast<int>(v);
}
std::uint64_t get_varint_count(ByteReader& in, const char* what) {
  const std::uint64_t n = in.get_varint();
  // Every item takes a byte at least.
  if (n > kMaxFrameItems || n > in.remaining()) {
    throw std::runtime_error(fmt::format("{}: count {} too large", what, n));
  }
  return n;
}

// p + v dt as the sim computes it (eq. A.22), never fused into one multiply-add (the
// volatile product): encoder and decoder must round alike (as trajectory_codec.cpp does).
double advance(double p, double v, double dt_s) {
  volatile double moved = v * dt_s;
  return p + moved;
}

// The self values in residual order (velocities first: the positions' predictions use them).
void self_values(const motion::RobotState& s, double* v) {
  v[0] = s.velocity_mps.x(), v[1] = s.velocity_mps.y(), v[2] = s.velocity_mps.z();
  v[3] = s.yaw_rate_radps;
  v[4] = s.position_m.x(), v[5] = s.position_m.y(), v[6] = s.position_m.z(), v[7] = s.yaw_rad;
}
void set_self(motion::RobotState& s, const double* v) {
  s.velocity_mps = {v[0], v[1], v[2]};
  s.yaw_rate_radps = v[3];
  s.position_m = {v[4], v[5], v[6]};
  s.yaw_rad = v[7];
}
// The predictions of the self values from the robot's last state (the positions' from this
// step's velocities, `now` 0..3).
void predicted_self(const motion::RobotState& last, const double* now, double dt_s, double* pred) {
  pred[0] = last.velocity_mps.x();
  pred[1] = last.velocity_mps.y();
  pred[2] = last.velocity_mps.z();
  pred[3] = last.yaw_rate_radps;
  pred[4] = advance(last.position_m.x(), now[0], dt_s);
  pred[5] = advance(last.position_m.y(), now[1], dt_s);
  pred[6] = advance(last.position_m.z(), now[2], dt_s);
  pred[7] = geometry::wrap_angle(advance(last.yaw_rad, now[3], dt_s));
}

constexpr int kEntryValues = 9;
void entry_values(const Neighbour& n, double* v) {
  v[0] = n.velocity_mps.x(), v[1] = n.velocity_mps.y(), v[2] = n.velocity_mps.z();
  v[3] = n.position_m.x(), v[4] = n.position_m.y(), v[5] = n.position_m.z();
  v[6] = n.yaw_rad, v[7] = n.radius_m, v[8] = n.body_radius_m;
}
void set_entry(Neighbour& n, const double* v) {
  n.velocity_mps = {v[0], v[1], v[2]};
  n.position_m = {v[3], v[4], v[5]};
  n.yaw_rad = v[6], n.radius_m = v[7], n.body_radius_m = v[8];
}

std::vector<int> get_ids(ByteReader& in, const char* what) {
  std::vector<int> ids(get_varint_count(in, what));
  std::int64_t last = 0;
  for (int& id : ids) {
    last = to_int(wrapping_add(last, unzigzag(in.get_varint())), what);
    id = static_cast<int>(last);
  }
  return ids;
}
}  // namespace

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

namespace {
constexpr int kIndexedIds = 1 << 15;  // robot ids found by index_by_id_ (others: a search)
constexpr std::size_t kMaxVarint = 10;
// What a record writes at most apart from its lists, sequence and estimates: index, mask,
// step, dt, time, plan, end reason size (and its text), self residuals.
constexpr std::size_t kRecordBytes = (2 + 5 + kSelfValues) * kMaxVarint;

void put_ids(FrameSink& out, const std::vector<int>& ids) {
  out.reserve((ids.size() + 1) * kMaxVarint);
  out.varint(ids.size());
  std::int64_t last = 0;
  for (const int id : ids) {
    out.varint(zigzag(id - last));
    last = id;
  }
}
}  // namespace

JournalCodec::JournalCodec(std::vector<int> robot_ids)
    : robot_ids_(std::move(robot_ids)),
      memo_(robot_ids_.size()),
      own_(robot_ids_.size()),
      own_frame_(robot_ids_.size(), -1) {
  for (std::size_t i = 0; i < robot_ids_.size(); ++i) {
    const int id = robot_ids_[i];
    if (id < 0 || id >= kIndexedIds) continue;
    if (static_cast<std::size_t>(id) >= index_by_id_.size()) index_by_id_.resize(id + 1, 0);
    index_by_id_[id] = static_cast<int>(i) + 1;
  }
}

// The robot index of `robot_id`, robot_ids_.size() when it is none of them.
std::size_t JournalCodec::index_of(int robot_id) const {
  if (robot_id >= 0 && static_cast<std::size_t>(robot_id) < index_by_id_.size()) {
    return static_cast<std::size_t>(index_by_id_[robot_id] - 1);  // -1: none, wraps to npos
  }
  const auto it = std::lower_bound(robot_ids_.begin(), robot_ids_.end(), robot_id);
  if (it == robot_ids_.end() || *it != robot_id) return robot_ids_.size();
  return static_cast<std::size_t>(it - robot_ids_.begin());
}

Neighbour JournalCodec::predicted_entry(int id) const {
  Neighbour n;
  if (id >= 0 && static_cast<std::size_t>(id) < last_entry_.size()) n = last_entry_[id];
  n.id = id;
  const std::size_t i = index_of(id);
  if (i < robot_ids_.size() && own_frame_[i] == frame_) {
    // A robot of this process: its neighbour entry is its own truth of this frame.
    n.position_m = own_[i].position_m;
    n.velocity_mps = own_[i].velocity_mps;
    n.yaw_rad = own_[i].yaw_rad;
  } else {
    for (int k = 0; k < 3; ++k)
      n.position_m[k] = advance(n.position_m[k], n.velocity_mps[k], dt_s_);
  }
  return n;
}

void JournalCodec::remember_entry(const Neighbour& n) {
  if (n.id < 0 || n.id >= kPredictedIds) return;
  if (static_cast<std::size_t>(n.id) >= last_entry_.size()) last_entry_.resize(n.id + 1);
  last_entry_[n.id] = n;
}

void JournalCodec::encode(ByteWriter& out, const std::vector<JournalEntry>& entries) {
  ++frame_;
  table_.clear();
  next_index_ = 0;
  FrameSink sink(frame_bytes_);
  const long long step = entries.empty() ? step_ + 1 : entries.front().observation->step;
  const double dt_s = entries.empty() ? dt_s_ : entries.front().observation->dt_s;
  sink.reserve(1 + 3 * kMaxVarint);
  sink.byte(kFrameKind);
  sink.varint(zigzag(wrapping_diff(step, wrapping_add(step_, 1))));
  sink.varint(bits(dt_s) ^ bits(dt_s_));
  sink.varint(entries.size());
  step_ = step;
  dt_s_ = dt_s;
  for (const JournalEntry& e : entries) encode_record(sink, e, step);
  sink.reserve((table_.entries().size() + 1) * (2 + kEntryValues) * kMaxVarint);
  sink.varint(table_.entries().size());
  std::int64_t last_id = 0;
  for (const Neighbour& n : table_.entries()) {
    sink.varint(zigzag(n.id - last_id));
    last_id = n.id;
    double now[kEntryValues], pred[kEntryValues];
    entry_values(n, now);
    entry_values(predicted_entry(n.id), pred);
    std::uint64_t residual[kEntryValues];
    std::uint32_t mask = (n.lost ? kLost : 0) | (n.standing ? kStanding : 0);
    for (int c = 0; c < kEntryValues; ++c) {
      residual[c] = bits(now[c]) ^ bits(pred[c]);
      mask |= static_cast<std::uint32_t>(residual[c] != 0) << c;
    }
    sink.varint(mask);
    for (int c = 0; c < kEntryValues; ++c) {
      if (residual[c] != 0) sink.varint(residual[c]);
    }
    remember_entry(n);
  }
  out.append(sink.bytes());
}

void JournalCodec::encode_record(FrameSink& out, const JournalEntry& e, long long frame_step) {
  // An agent host adds its robots in ascending order: the next index is the usual answer.
  std::size_t i = next_index_;
  if (i >= robot_ids_.size() || robot_ids_[i] != e.robot_id) i = index_of(e.robot_id);
  if (i >= robot_ids_.size()) {
    throw std::invalid_argument(fmt::format("robot {} is not one of this journal", e.robot_id));
  }
  next_index_ = i + 1;
  Memo& m = memo_[i];
  const Observation& o = *e.observation;
  const double time_s = static_cast<double>(o.step) * o.dt_s;
  double now[kSelfValues], pred[kSelfValues];
  self_values(o.self, now);
  predicted_self(m.self, now, o.dt_s, pred);
  std::uint64_t residual[kSelfValues];
  std::uint32_t mask = 0;
  for (int c = 0; c < kSelfValues; ++c) {
    residual[c] = bits(now[c]) ^ bits(pred[c]);
    mask |= static_cast<std::uint32_t>(residual[c] != 0) << c;
  }
  places_.clear();
  for (const Neighbour& n : o.neighbours) places_.push_back(table_.ref(n));
  const bool has_seen = e.seen && !e.seen->empty();
  const auto flag = [](bool on, std::uint32_t bit) { return on ? bit : 0u; };
  mask |= flag(o.step != frame_step, kStep) | flag(bits(o.dt_s) != bits(dt_s_), kDt) |
          flag(bits(o.time_s) != bits(time_s), kTime) | flag(o.plan_id != m.plan_id, kPlan) |
          flag(o.self_lost, kSelfLost) | flag(o.camera_frame, kCameraFrame) |
          flag(o.finished, kFinished) | flag(!o.end_reason.empty(), kEndReason) |
          flag(places_ != m.places, kPlaces) | flag(!o.newly_done.empty(), kDone) |
          flag(!o.newly_failed.empty(), kFailed) | flag(e.adopted != nullptr, kAdopted) |
          flag(e.frame_processed, kFrameProcessed) | flag(has_seen, kSeen) |
          flag(e.poi_revision != m.poi_revision, kRevision);
  out.reserve(kRecordBytes + o.end_reason.size());
  out.varint(i);
  out.varint(mask);
  if (mask & kStep) out.varint(zigzag(wrapping_diff(o.step, frame_step)));
  if (mask & kDt) out.varint(bits(o.dt_s) ^ bits(dt_s_));
  if (mask & kTime) out.varint(bits(o.time_s) ^ bits(time_s));
  if (mask & kPlan) out.varint(zigzag(std::int64_t{o.plan_id} - m.plan_id));
  if (mask & kEndReason) {
    out.varint(o.end_reason.size());
    out.append(o.end_reason);
  }
  for (int c = 0; c < kSelfValues; ++c) {
    if (residual[c] != 0) out.varint(residual[c]);
  }
  if (mask & kPlaces) {
    out.reserve((places_.size() + 1) * kMaxVarint);
    out.varint(places_.size());
    for (const std::uint32_t p : places_) out.varint(p);
    m.places.assign(places_.begin(), places_.end());
  }
  if (mask & kDone) put_ids(out, o.newly_done);
  if (mask & kFailed) put_ids(out, o.newly_failed);
  if (mask & (kAdopted | kSeen)) {
    ByteWriter rare;  // fixed width, seldom: a plan change, a camera frame with tags
    if (mask & kAdopted) put_sequence(rare, *e.adopted);
    if (mask & kSeen) {
      rare.put_varint(e.seen->size());
      for (const perception::RawObservation& s : *e.seen) put_seen(rare, s);
    }
    out.append(rare.bytes());
  }
  out.reserve(kMaxVarint);
  if (mask & kRevision) out.varint(zigzag(std::int64_t{e.poi_revision} - m.poi_revision));
  m.self = o.self;
  m.plan_id = o.plan_id;
  m.poi_revision = e.poi_revision;
  own_[i] = o.self;
  own_frame_[i] = frame_;
}

void JournalCodec::decode(std::string_view payload, std::vector<JournalRecord>* out) {
  ByteReader in(payload);
  if (payload.empty() || in.get<std::uint8_t>() != kFrameKind) {
    throw std::runtime_error("not a frame of robot steps");
  }
  ++frame_;
  const long long step = wrapping_add(wrapping_add(step_, 1), unzigzag(in.get_varint()));
  const double dt_s = from_bits(in.get_varint() ^ bits(dt_s_));
  const std::size_t count = get_varint_count(in, "records");
  step_ = step;
  dt_s_ = dt_s;
  const std::size_t first = out->size();
  out->resize(first + count);
  if (frame_places_.size() < count) frame_places_.resize(count);
  for (std::size_t r = 0; r < count; ++r) {
    decode_record(in, step, &(*out)[first + r], &frame_places_[r]);
  }
  std::vector<Neighbour> table(get_varint_count(in, "neighbour table"));
  std::int64_t last_id = 0;
  for (Neighbour& n : table) {
    last_id = to_int(wrapping_add(last_id, unzigzag(in.get_varint())), "neighbour id");
    const std::uint64_t mask = in.get_varint();
    if (mask > kEntryBits)
      throw std::runtime_error(fmt::format("neighbour {}: mask {}", last_id, mask));
    n = predicted_entry(static_cast<int>(last_id));
    double v[kEntryValues];
    entry_values(n, v);
    for (int c = 0; c < kEntryValues; ++c) {
      if (mask & (1u << c)) v[c] = from_bits(bits(v[c]) ^ in.get_varint());
    }
    set_entry(n, v);
    n.lost = (mask & kLost) != 0;
    n.standing = (mask & kStanding) != 0;
    remember_entry(n);
  }
  if (!in.at_end()) throw std::runtime_error("bytes left after the frame");
  for (std::size_t r = 0; r < count; ++r) {
    std::vector<Neighbour>& neighbours = (*out)[first + r].observation.neighbours;
    neighbours.clear();
    for (const std::uint32_t p : frame_places_[r]) {
      if (p >= table.size()) {
        throw std::runtime_error(fmt::format("neighbour {} of a table of {}", p, table.size()));
      }
      neighbours.push_back(table[p]);
    }
  }
}

void JournalCodec::decode_record(ByteReader& in, long long frame_step, JournalRecord* r,
                                 std::vector<std::uint32_t>* places) {
  const std::uint64_t index = in.get_varint();
  if (index >= robot_ids_.size()) {
    throw std::runtime_error(fmt::format("robot {} of a journal of {}", index, robot_ids_.size()));
  }
  const auto i = static_cast<std::size_t>(index);
  Memo& m = memo_[i];
  const std::uint64_t mask = in.get_varint();
  if (mask > kRecordBits) throw std::runtime_error(fmt::format("record mask {}", mask));
  r->robot_id = robot_ids_[i];
  Observation& o = r->observation;
  o.step = mask & kStep ? wrapping_add(frame_step, unzigzag(in.get_varint())) : frame_step;
  o.dt_s = mask & kDt ? from_bits(bits(dt_s_) ^ in.get_varint()) : dt_s_;
  const double time_s = static_cast<double>(o.step) * o.dt_s;
  o.time_s = mask & kTime ? from_bits(bits(time_s) ^ in.get_varint()) : time_s;
  o.plan_id =
      mask & kPlan ? to_int(wrapping_add(m.plan_id, unzigzag(in.get_varint())), "plan") : m.plan_id;
  o.self_lost = (mask & kSelfLost) != 0;
  o.camera_frame = (mask & kCameraFrame) != 0;
  o.finished = (mask & kFinished) != 0;
  o.end_reason.clear();
  if (mask & kEndReason) {
    const std::uint64_t n = get_varint_count(in, "end reason");
    for (std::uint64_t k = 0; k < n; ++k) o.end_reason.push_back(static_cast<char>(in.get<char>()));
  }
  double now[kSelfValues] = {}, pred[kSelfValues];
  for (int c = 0; c < kSelfValues; ++c) {
    if (c == 0 || c == 4) predicted_self(m.self, now, o.dt_s, pred);  // 4..7 use now 0..3
    now[c] = from_bits(mask & (1u << c) ? bits(pred[c]) ^ in.get_varint() : bits(pred[c]));
  }
  set_self(o.self, now);
  if (mask & kPlaces) {
    m.places.resize(get_varint_count(in, "neighbours"));
    for (std::uint32_t& p : m.places) {
      const std::uint64_t place = in.get_varint();
      if (place >= kMaxFrameItems)
        throw std::runtime_error(fmt::format("neighbour place {}", place));
      p = static_cast<std::uint32_t>(place);
    }
  }
  places->assign(m.places.begin(), m.places.end());
  o.newly_done = mask & kDone ? get_ids(in, "newly done tasks") : std::vector<int>{};
  o.newly_failed = mask & kFailed ? get_ids(in, "newly failed tasks") : std::vector<int>{};
  if (mask & kAdopted) r->adopted = get_sequence(in);
  r->frame_processed = (mask & kFrameProcessed) != 0;
  if (mask & kSeen) {
    r->seen.resize(get_varint_count(in, "raw estimates"));
    for (perception::RawObservation& s : r->seen) s = get_seen(in);
  }
  r->poi_revision =
      mask & kRevision
          ? to_int(wrapping_add(m.poi_revision, unzigzag(in.get_varint())), "POI revision")
          : m.poi_revision;
  m.self = o.self;
  m.plan_id = o.plan_id;
  m.poi_revision = r->poi_revision;
  own_[i] = o.self;
  own_frame_[i] = frame_;
}

}  // namespace tcf::agent
