#pragma once
// The coordinator's journal (<out>/coordinator_journal.json): what a restarted coordinator
// cannot get back from DDS. Transient-local samples live in their writer's history, so the
// sequences, mission status and replies of a coordinator that died are gone with it (Cyclone
// as packaged in Debian has no durability service); the task set, the book of every task,
// the plan history and the answered requests are therefore journaled at every change,
// written through a temporary file and a rename. What the others still hold comes from DDS
// as before: announces, task statuses and POI topics from the agents, the truth (its step,
// done set, lost robots and a pending hold) from the sim, unanswered requests from clients.
#include <nlohmann/json.hpp>
#include <string>

#include "coordinator/allocation/allocator.hpp"
#include "coordinator/mission/mission_tracker.hpp"

namespace tcf::mission {

class OnlineMission;

/// Everything journaled besides the mission itself.
struct JournalHeader {
  long hold_counter = 0;      ///< sim/control hold requests written so far
  int restarts = 0;           ///< coordinator restarts so far
  double started_unix_s = 0;  ///< when the first plan was published (system clock), s
};

nlohmann::json allocation_to_json(const alloc::AllocationResult& result);
alloc::AllocationResult allocation_from_json(const nlohmann::json& json);

nlohmann::json tracker_to_json(const MissionTracker& tracker);
void tracker_from_json(const nlohmann::json& json, MissionTracker& tracker);

nlohmann::json journal_to_json(const JournalHeader& header, const OnlineMission& online,
                               const alloc::AllocationResult& allocation);

/// Restores `online` (built from the scenario) from a journal; returns its header.
/// Throws nlohmann::json exceptions or InputError on a malformed journal (the caller names
/// the file).
JournalHeader restore_journal(const nlohmann::json& journal, OnlineMission& online);

/// Reads <out>/coordinator_journal.json; throws InputError naming the file and the key.
nlohmann::json read_journal(const std::string& path);

}  // namespace tcf::mission
