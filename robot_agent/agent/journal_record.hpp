#pragma once
// One answered step of one robot's agent, as its process journals it (agent_journal.hpp):
// everything the agent's decisions of that step depended on that a restarted agent can no
// longer get from DDS. Replaying the records in order through the same code rebuilds the
// whole agent state bit for bit (task manager, waypoint follower, global route, ORCA's
// neighbour agents, usage, the fleet's done and failed sets), since that code is a
// deterministic function of them:
//   - the observation of the step (truth snapshot: pose, neighbours, the step's newly done
//     and failed tasks), doubles as their bits;
//   - the task sequence adopted at the step (the plan the truth named changed);
//   - the camera frame's outcome: whether one was processed and its raw tag estimates (the
//     pixels are not kept: the tag detection is replaced by its result, while the pose-error
//     generator is drawn from again the same way), and the POI revision after the step.
//
// The records of one write (the robots of a process at one step) form one frame, encoded by
// JournalCodec against the frames before it (format 2, docs/online.md): every double is the
// XOR of its bits with a prediction (a velocity: the robot's last one; a position: the last
// one advanced by this velocity, as the sim integrates: mostly zero), written as a varint
// with a bit of the record's mask telling which are not zero; what did not change (plan,
// neighbour list, POI revision) costs a bit. The neighbours are the bulk: each distinct one
// of a frame goes once into the frame's table, predicted from that robot's own record of
// the frame when the process has it (the robots of an agent host see each other), else from
// its last entry, and a record names its neighbours by their place in the table.
// Pure (no DDS, no files), so the codec is fuzzed and round-trip tested on its own.
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/core/byte_codec.hpp"
#include "common/perception/poi_estimate.hpp"
#include "robot_agent/agent/observation.hpp"
#include "robot_agent/agent/sequence_check.hpp"

namespace tcf::agent {

class FrameSink;  // journal_codec.cpp: the frame's bytes as they are encoded

struct JournalRecord {
  int robot_id = -1;
  /// The step's observation with its newly_done and newly_failed; its done and failed sets
  /// are left empty (the agent adds the changes up again).
  Observation observation;
  std::optional<TaskSequence> adopted;           ///< the sequence adopted at this step, if any
  bool frame_processed = false;                  ///< a camera frame of the step was localised
  std::vector<perception::RawObservation> seen;  ///< its raw estimates (frame_processed)
  int poi_revision = 0;                          ///< PoiEstimate samples written after the step
};

/// One robot's step as the codec encodes it: the same fields by reference (valid until the
/// frame is encoded), so that an agent host queues its robots' steps without copying them.
struct JournalEntry {
  int robot_id = -1;
  const Observation* observation = nullptr;
  const TaskSequence* adopted = nullptr;  ///< null: none adopted at this step
  bool frame_processed = false;
  const std::vector<perception::RawObservation>* seen = nullptr;  ///< null: none
  int poi_revision = 0;
};

/// Equal bit for bit (a -0.0 is not a 0.0, and a NaN equals its own bits). Inline: every
/// neighbour of every record is compared so.
inline bool same_bits(const Neighbour& a, const Neighbour& b) {
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  // A vector's three doubles are contiguous: one compare of 24 bytes each (two loads).
  constexpr std::size_t kVector = 3 * sizeof(double);
  return std::memcmp(a.position_m.data(), b.position_m.data(), kVector) == 0 &&
         std::memcmp(a.velocity_mps.data(), b.velocity_mps.data(), kVector) == 0 &&
         ((bits(a.yaw_rad) ^ bits(b.yaw_rad)) | (bits(a.radius_m) ^ bits(b.radius_m)) |
          (bits(a.body_radius_m) ^ bits(b.body_radius_m))) == 0 &&
         a.id == b.id && a.lost == b.lost && a.standing == b.standing;
}

/// The distinct neighbours of the records of one frame, in the order first met.
class NeighbourTable {
 public:
  /// The place of an entry equal to `n` bit for bit, added when there is none.
  std::uint32_t ref(const Neighbour& n) {
    // Most calls: a neighbour another robot of the frame saw already.
    if (n.id >= 0 && static_cast<std::size_t>(n.id) < place_of_.size()) {
      const std::uint32_t first = place_of_[static_cast<std::size_t>(n.id)];
      if (first > 0 && same_bits(entries_[first - 1], n)) return first - 1;
    }
    return add(n);
  }
  const std::vector<Neighbour>& entries() const { return entries_; }
  void clear();

 private:
  // Ids below this are looked up in place_of_ (most steps: every neighbour found at once);
  // others, and a second entry of one id, by a scan.
  static constexpr int kDirectIds = 1 << 20;
  std::uint32_t add(const Neighbour& n);  // ref() when the first entry of its id is not it
  std::vector<Neighbour> entries_;
  std::vector<std::uint32_t> place_of_;  // by id: place + 1 of its first entry, 0: none
};

/// Encodes and decodes the frames of one process's journal, each against the ones before
/// (so a journal is read from its start, and a resumed one goes on encoding from the state
/// its reading left). One instance per journal; no allocation per frame once warmed up.
class JournalCodec {
 public:
  /// The robots of the process (ascending); records name them by their place here.
  explicit JournalCodec(std::vector<int> robot_ids);

  /// Appends the payload of the frame of `entries` (robots of robot_ids: std::invalid_argument
  /// otherwise) and takes it as the base of the next frame's predictions.
  void encode(ByteWriter& out, const std::vector<JournalEntry>& entries);
  /// Appends the records of a frame's payload to `out`, and takes it as the base of the next
  /// frame's; throws std::runtime_error naming what is wrong (cut short, a count, place,
  /// robot or flag out of range, bytes left over), after which the codec is unusable.
  void decode(std::string_view payload, std::vector<JournalRecord>* out);

 private:
  struct Memo {  // what a robot's last record left for the predictions
    motion::RobotState self;
    int plan_id = 0;
    int poi_revision = 0;
    std::vector<std::uint32_t> places;  // of its neighbours in its frame's table
  };
  std::size_t index_of(int robot_id) const;
  void encode_record(FrameSink& out, const JournalEntry& e, long long frame_step);
  void decode_record(ByteReader& in, long long frame_step, JournalRecord* r,
                     std::vector<std::uint32_t>* places);
  // The nine values (journal_frame.hpp's entry_values order) predicted for a table entry of
  // `id`, and what a table entry leaves for the next frame's.
  void predicted_entry(int id, double* pred) const;
  void remember_entry(int id, const double* values);

  std::vector<int> robot_ids_;
  std::vector<int> index_by_id_;  // robot index + 1 by id (below kIndexedIds), 0: none
  std::size_t next_index_ = 0;    // where encoding looks first (records ascend)
  std::string frame_bytes_;       // encoding: the frame, reused
  std::vector<Memo> memo_;        // by robot index
  std::vector<long> own_frame_;   // by robot index: the frame of its last record, -1: none
  std::vector<std::array<double, 9>> last_entry_;         // by id (below kPredictedIds): last entry
  long frame_ = -1;                                       // frames encoded or decoded - 1
  long long step_ = -1;                                   // the last frame's step
  double dt_s_ = 0.0;                                     // and its step length
  NeighbourTable table_;                                  // encoding: the current frame's
  std::vector<std::uint32_t> places_;                     // encoding: the current record's
  std::vector<std::vector<std::uint32_t>> frame_places_;  // decoding: each record's
};

/// The fixed-width codecs of what a record rarely holds (an adopted sequence, raw tag
/// estimates); the get_ functions throw std::runtime_error naming what is wrong.
void put_sequence(ByteWriter& out, const TaskSequence& s);
TaskSequence get_sequence(ByteReader& in);
void put_seen(ByteWriter& out, const perception::RawObservation& o);
perception::RawObservation get_seen(ByteReader& in);

}  // namespace tcf::agent
