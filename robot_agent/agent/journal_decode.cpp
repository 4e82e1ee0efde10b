// JournalCodec's decoding (journal_frame.hpp has the format): every count, place, robot and
// flag is checked, so that a corrupt journal fails with a reason instead of crashing.
#include <fmt/format.h>

#include <limits>
#include <stdexcept>

#include "robot_agent/agent/journal_frame.hpp"

namespace tcf::agent {
using namespace journal_frame;
namespace {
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
    n.id = static_cast<int>(last_id);
    double v[kEntryValues];
    predicted_entry(n.id, v);
    for (int c = 0; c < kEntryValues; ++c) {
      if (mask & (1u << c)) v[c] = from_bits(bits(v[c]) ^ in.get_varint());
    }
    set_entry(n, v);
    n.lost = (mask & kLost) != 0;
    n.standing = (mask & kStanding) != 0;
    remember_entry(n.id, v);
  }
  if (!in.at_end()) throw std::runtime_error("bytes left after the frame");
  for (std::size_t r = 0; r < count; ++r) {
    std::vector<Neighbour>& neighbours = (*out)[first + r].observation.neighbours;
    neighbours.clear();
    neighbours.reserve(frame_places_[r].size());  // one allocation per record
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
  own_frame_[i] = frame_;
}

}  // namespace tcf::agent
