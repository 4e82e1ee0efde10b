#pragma once
// Validation of the fleet samples the system monitor reads (fleet/announce, fleet/state,
// mission/task_status, sim/truth), pure (no DDS call) so that libFuzzer drives it
// (tests/fuzz/fuzz_dds_samples.cpp). `scenario` is the mission as it stands (the scenario's
// tasks plus those added while it runs), so every id a valid sample carries is in it.
#include <cstddef>
#include <optional>
#include <string>

#include "common/core/checked.hpp"
#include "common/scenario/scenario.hpp"
#include "coordinator/mission/mission_tracker.hpp"
#include "idl/fleet.h"
#include "idl/mission.h"
#include "idl/sim.h"

namespace tcf::mission {

/// Longest sim/truth end_reason accepted, characters (the sim's reasons are one line).
inline constexpr std::size_t kMaxEndReasonChars = 4096;

/// Why a fleet/announce is rejected (robot not in the scenario, another robot type than the
/// scenario's, a non-finite start pose, a NaN or negative capacity; +inf is unlimited), or
/// nullopt when it is valid.
std::optional<std::string> check_announce(const tcf_msg_RobotAnnounce& msg,
                                          const Scenario& scenario);

/// Why the fleet/state of robot msg.robot_id is rejected (not in the scenario, non-finite pose,
/// velocity or usage, a negative step, plan id or tasks_done count, a current task below -1), or
/// nullopt.
std::optional<std::string> check_state(const tcf_msg_RobotState& msg, const Scenario& scenario);

/// The task's phase, or why a mission/task_status is rejected (unknown task or robot, an
/// unknown state, a step below -1, a non-finite usage).
Checked<TaskPhase> check_status(const tcf_msg_TaskStatus& msg, const Scenario& scenario);

/// The parts of a snapshot check_truth reads beyond its step-level fields (O(1) plus the
/// lost ids): the system monitor reads the robots only at a hold or the end, and the done
/// list only when it grew.
struct TruthParts {
  bool robots = true;      ///< the robot entries, O(robots)
  bool done_tasks = true;  ///< the done list, O(done tasks)
};

/// Why a sim/truth snapshot is rejected, or nullopt when it is valid. Always: a negative step
/// or plan id, a non-finite or negative time, a dt that is not > 0, a non-finite or negative
/// separation, a non-finite clearance, lost robot ids not strictly ascending or unknown, an
/// end_reason longer than kMaxEndReasonChars. parts.robots (or a robot list not of the
/// mission's length): not every robot listed, a robot unknown or listed twice,
/// with a non-finite pose, velocity, usage or travelled distance, a radius_m not > 0 or a
/// negative body_radius_m, an unknown phase, a task below -1 or a negative POI revision.
/// parts.done_tasks: ids not strictly ascending or unknown. Unique known ids bound every
/// list by the mission.
std::optional<std::string> check_truth(const tcf_msg_TruthSnapshot& msg, const Scenario& scenario,
                                       TruthParts parts = {});

}  // namespace tcf::mission
