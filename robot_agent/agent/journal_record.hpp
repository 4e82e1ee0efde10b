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
// Pure (no DDS, no files), so the codec is fuzzed and round-trip tested on its own.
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

/// Appends the record of one step to `out` (no framing: agent_journal.hpp frames it).
/// `observation.newly_done`/`newly_failed` are the step's changes; `adopted` nullptr: none.
void encode_record(ByteWriter& out, int robot_id, const Observation& observation,
                   const TaskSequence* adopted, bool frame_processed,
                   const std::vector<perception::RawObservation>& seen, int poi_revision);

/// The record `bytes` hold; throws std::runtime_error naming what is wrong (truncated, a
/// count or enum out of range, bytes left over).
JournalRecord decode_record(std::string_view bytes);

}  // namespace tcf::agent
