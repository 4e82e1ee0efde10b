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
// The neighbours are the bulk: robots of one agent host see each other, so each distinct
// neighbour of a step goes once into the step's NeighbourTable (written before the step's
// records) and a record names its neighbours by their place in it.
// Pure (no DDS, no files), so the codec is fuzzed and round-trip tested on its own.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/core/byte_codec.hpp"
#include "common/perception/poi_estimate.hpp"
#include "robot_agent/agent/observation.hpp"
#include "robot_agent/agent/sequence_check.hpp"

namespace tcf::agent {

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

/// The distinct neighbours of the records of one write, in the order first met.
class NeighbourTable {
 public:
  /// The place of an entry equal to `n` bit for bit, added when there is none.
  std::uint32_t ref(const Neighbour& n);
  const std::vector<Neighbour>& entries() const { return entries_; }
  void clear();

 private:
  // Ids below this are looked up in place_of_ (most steps: every neighbour found at once);
  // others, and a second entry of one id, by a scan.
  static constexpr int kDirectIds = 1 << 20;
  std::vector<Neighbour> entries_;
  std::vector<std::uint32_t> place_of_;  // by id: place + 1 of its first entry, 0: none
};

/// What a journal frame holds (its payload's first byte).
enum class JournalPayload : std::uint8_t { kTable = 'T', kRecord = 'R' };

/// Appends the payload of a table (its kind byte first; no framing: agent_journal.hpp frames
/// it).
void encode_table(ByteWriter& out, const std::vector<Neighbour>& entries);
/// The entries a table payload (its kind byte included) holds; throws std::runtime_error
/// naming what is wrong.
std::vector<Neighbour> decode_table(std::string_view bytes);

/// Appends the payload of one robot's step (its kind byte first), its neighbours as places in
/// `table` (added there when new). `observation.newly_done`/`newly_failed` are the step's
/// changes; `adopted` nullptr: none.
void encode_record(ByteWriter& out, NeighbourTable& table, int robot_id,
                   const Observation& observation, const TaskSequence* adopted,
                   bool frame_processed, const std::vector<perception::RawObservation>& seen,
                   int poi_revision);

/// The record a payload (its kind byte included) holds, its neighbours taken from `table`;
/// throws std::runtime_error naming what is wrong (truncated, a count, place or enum out of
/// range, bytes left over).
JournalRecord decode_record(std::string_view bytes, const std::vector<Neighbour>& table);

/// The payload's kind; throws std::runtime_error for an empty or unknown one.
JournalPayload payload_kind(std::string_view bytes);

}  // namespace tcf::agent
