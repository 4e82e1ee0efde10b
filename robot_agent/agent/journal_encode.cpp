// JournalCodec's encoding (journal_frame.hpp has the format).
#include <fmt/format.h>

#include <stdexcept>

#include "robot_agent/agent/journal_frame.hpp"

namespace tcf::agent {
using namespace journal_frame;

namespace {
constexpr int kIndexedIds = 1 << 15;  // robot ids found by index_by_id_ (others: a search)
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

void JournalCodec::predicted_entry(int id, double* pred) const {
  const bool seen = id >= 0 && static_cast<std::size_t>(id) < last_entry_.size();
  std::memcpy(pred, (seen ? last_entry_[id] : kNoEntry).data(), sizeof(double) * kEntryValues);
  const std::size_t i = index_of(id);
  if (i < robot_ids_.size() && own_frame_[i] == frame_) {
    // A robot of this process: its neighbour entry is its own truth of this frame.
    const motion::RobotState& own = memo_[i].self;
    for (int k = 0; k < 3; ++k) {
      pred[k] = own.velocity_mps[k];
      pred[3 + k] = own.position_m[k];
    }
    pred[6] = own.yaw_rad;
  } else {
    for (int k = 0; k < 3; ++k) pred[3 + k] = advance(pred[3 + k], pred[k], dt_s_);
  }
}

void JournalCodec::remember_entry(int id, const double* values) {
  if (id < 0 || id >= kPredictedIds) return;
  if (static_cast<std::size_t>(id) >= last_entry_.size()) {
    last_entry_.resize(id + 1, kNoEntry);
  }
  std::memcpy(last_entry_[id].data(), values, sizeof(double) * kEntryValues);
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
    predicted_entry(n.id, pred);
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
    remember_entry(n.id, now);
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
  own_frame_[i] = frame_;
}

}  // namespace tcf::agent
