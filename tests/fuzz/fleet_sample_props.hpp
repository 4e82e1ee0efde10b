#pragma once
// Properties the system monitor relies on when a validator of coordinator/mission/
// fleet_sample_check accepts a fleet/announce, fleet/state, mission/task_status or sim/truth
// sample (fuzz_dds_samples.cpp drives them): finite numbers, ids of the scenario, a known
// enum value, each robot once in a truth, done ids ascending and known.
#include <cmath>
#include <cstring>
#include <set>

#include "common/dds/sequence.hpp"
#include "coordinator/mission/fleet_sample_check.hpp"
#include "tests/fuzz/fuzz_input.hpp"

namespace tcf::fuzz {

inline bool finite(const tcf_msg_Pose& p) {
  return all_finite({p.x, p.y, p.z, p.roll, p.pitch, p.yaw});
}
inline bool finite(const tcf_msg_Twist& v) { return all_finite({v.vx, v.vy, v.vz, v.yaw_rate}); }

inline void fleet_announce(const tcf_msg_RobotAnnounce& m, const Scenario& scenario) {
  if (mission::check_announce(m, scenario)) return;
  const int index = scenario.robot_index(m.robot_id);
  require(index >= 0, "accepted announce names a scenario robot");
  require(dds::text(m.type) == to_string(scenario.robots[static_cast<std::size_t>(index)].type),
          "accepted announce has the scenario's robot type");
  require(finite(m.start) && m.capacity_m >= 0.0, "accepted announce finite, capacity >= 0");
}

inline void fleet_state(const tcf_msg_RobotState& m, const Scenario& scenario) {
  if (mission::check_state(m, scenario)) return;
  require(scenario.robot_index(m.robot_id) >= 0, "accepted state names a scenario robot");
  require(finite(m.pose) && finite(m.velocity) && std::isfinite(m.usage_m),
          "accepted state finite");
  require(m.step >= 0 && m.current_task >= -1, "accepted state step and task in range");
}

inline void fleet_status(const tcf_msg_TaskStatus& m, const Scenario& scenario) {
  const auto checked = mission::check_status(m, scenario);
  if (rejection(checked)) return;
  require(scenario.task_index(m.task_id) >= 0 && scenario.robot_index(m.robot_id) >= 0,
          "accepted status names a scenario task and robot");
  const int state = static_cast<int>(m.state);
  require(state >= tcf_msg_TASK_ASSIGNED && state <= tcf_msg_TASK_CANCELLED,
          "accepted status has a known state");
  const mission::TaskPhase phase = std::get<mission::TaskPhase>(checked);
  require(phase != mission::TaskPhase::kUnassigned, "a status phase is one an agent reports");
  require(std::isfinite(m.usage_m) && m.start_step >= -1 && m.finish_step >= -1,
          "accepted status finite, steps >= -1");
}

inline void fleet_truth(const tcf_msg_TruthSnapshot& m, const Scenario& scenario) {
  if (mission::check_truth(m, scenario)) return;
  require(m.step >= 0 && m.dt_s > 0.0 && all_finite({m.dt_s, m.time_s}) &&
              all_finite({m.min_separation_m, m.min_clearance_m, m.min_obstacle_clearance_m}),
          "accepted truth has a step and finite times");
  long long last_lost = -1;
  for (const int32_t id : dds::view(m.lost_robots)) {
    require(id > last_lost && scenario.robot_index(id) >= 0, "accepted lost ids ascend, known");
    last_lost = id;
  }
  std::set<int> robots;
  for (const tcf_msg_RobotTruth& r : dds::view(m.robots)) {
    require(scenario.robot_index(r.robot_id) >= 0, "accepted truth robot in the scenario");
    require(robots.insert(r.robot_id).second, "accepted truth lists each robot once");
    require(finite(r.pose) && finite(r.velocity) && all_finite({r.usage_m, r.travelled_m}),
            "accepted truth robot finite");
    const int phase = static_cast<int>(r.phase);
    require(phase >= tcf_msg_PHASE_IDLE && phase <= tcf_msg_PHASE_ACTIVE,
            "accepted truth robot phase known");
  }
  long long previous = -1;
  for (const int32_t id : dds::view(m.done_tasks)) {
    require(id > previous && scenario.task_index(id) >= 0, "accepted done ids ascend, known");
    previous = id;
  }
  require(m.done_tasks._length <= scenario.tasks.size(), "done list bounded by the mission");
  require(m.end_reason == nullptr || std::strlen(m.end_reason) <= mission::kMaxEndReasonChars,
          "accepted end_reason bounded");
}

}  // namespace tcf::fuzz
