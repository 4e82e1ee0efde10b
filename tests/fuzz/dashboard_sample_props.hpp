#pragma once
// Properties the dashboard's views rely on when common/dds/sample_check accepts a sample
// (fuzz_dds_samples.cpp drives them): the message convert.hpp makes of it has no NaN, ids in
// range, each robot once in a truth, lists within kMaxSampleItems, and the sample's enum
// value is a known one (the conversion would otherwise map it silently to a default).
#include <cmath>
#include <set>

#include "common/dds/sample_check.hpp"
#include "dashboard/dds/convert.hpp"
#include "tests/fuzz/fuzz_input.hpp"

namespace tcf::fuzz {

inline bool finite(const dash::Pose& p) { return all_finite({p.x, p.y, p.z, p.yaw_rad}); }
inline bool ids_ok(const std::vector<int>& ids) {
  for (const int id : ids) {
    if (id < 0) return false;
  }
  return ids.size() <= dds::kMaxSampleItems;
}

inline void dash_announce(const tcf_msg_RobotAnnounce& s) {
  if (dds::check_sample(s)) return;
  const dash::AnnounceMsg m = dash::from_dds(s);
  require(m.robot_id >= 0 && robot_type_from_string(m.type).has_value(), "announce id, type");
  require(finite(m.start) && m.capacity_m >= 0.0, "announce finite, capacity >= 0");
}

inline void dash_state(const tcf_msg_RobotState& s) {
  if (dds::check_sample(s)) return;
  const dash::StateMsg m = dash::from_dds(s);
  require(m.robot_id >= 0 && m.step >= 0 && m.current_task >= -1, "state ids in range");
  require(finite(m.pose) && std::isfinite(m.usage_m), "state finite");
}

inline void dash_sequence(const tcf_msg_TaskSequence& s) {
  if (dds::check_sample(s)) return;
  const dash::SequenceMsg m = dash::from_dds(s);
  require(m.robot_id >= 0 && m.plan_id > 0 && std::isfinite(m.planned_usage_m), "sequence head");
  require(m.tasks.size() <= dds::kMaxSampleItems, "sequence bounded");
  std::set<int> ids;
  for (const dash::TaskSpecMsg& t : m.tasks) {
    require(t.id >= 0 && ids.insert(t.id).second, "sequence task ids >= 0, unique");
    require(task_type_from_string(t.type).has_value(), "sequence task type known");
    require(all_finite({t.x, t.y, t.z, t.cost_m}) && ids_ok(t.prerequisites),
            "sequence task finite, prerequisites in range");
    for (const auto& v : {t.geometry.height_m, t.geometry.width_m, t.geometry.side_m,
                          t.geometry.heading_rad, t.geometry.swath_m}) {
      require(!v || std::isfinite(*v), "sequence task geometry finite");
    }
  }
}

inline void dash_task_status(const tcf_msg_TaskStatus& s) {
  if (dds::check_sample(s)) return;
  const int state = static_cast<int>(s.state);
  require(state >= tcf_msg_TASK_ASSIGNED && state <= tcf_msg_TASK_CANCELLED, "status state");
  const dash::TaskStatusMsg m = dash::from_dds(s);
  require(m.task_id >= 0 && m.robot_id >= 0 && std::isfinite(m.usage_m), "status ids, usage");
}

inline void dash_mission_status(const tcf_msg_MissionStatus& s) {
  if (dds::check_sample(s)) return;
  const int state = static_cast<int>(s.state);
  require(state >= tcf_msg_MISSION_ALLOCATING && state <= tcf_msg_MISSION_ABORTED,
          "mission state known");
  const dash::MissionStatusMsg m = dash::from_dds(s);
  require(m.planned_makespan_s >= 0.0 && m.total_cost_m >= 0.0, "mission figures not NaN");
  require(m.reason.size() <= dds::kMaxSampleTextChars, "mission reason bounded");
}

inline void dash_poi(const tcf_msg_PoiEstimate& s) {
  if (dds::check_sample(s)) return;
  const dash::PoiEstimateMsg m = dash::from_dds(s);
  require(m.robot_id >= 0 && m.tag_id >= -1 && m.tag_id <= dds::kMaxPoiTagId, "poi ids");
  require(all_finite({m.x, m.y, m.z}) && m.observations >= 1, "poi finite, observed");
}

inline void dash_truth(const tcf_msg_TruthSnapshot& s) {
  if (dds::check_sample(s)) return;
  const dash::TruthMsg m = dash::from_dds(s);
  require(m.step >= 0 && m.dt_s > 0.0 && all_finite({m.time_s, m.dt_s}), "truth time");
  require(all_finite({m.min_separation_m, m.min_clearance_m, m.min_obstacle_clearance_m}),
          "truth separation finite");
  require(m.robots.size() <= dds::kMaxSampleItems && ids_ok(m.done_tasks), "truth bounded");
  std::set<int> ids;
  for (const dash::RobotTruthMsg& r : m.robots) {
    require(r.robot_id >= 0 && ids.insert(r.robot_id).second, "truth robot ids >= 0, unique");
    require(finite(r.pose) && all_finite({r.usage_m, r.travelled_m, r.radius_m}),
            "truth robot finite");
  }
  for (const tcf_msg_RobotTruth& r : dds::view(s.robots)) {
    const int phase = static_cast<int>(r.phase);
    require(phase >= tcf_msg_PHASE_IDLE && phase <= tcf_msg_PHASE_ACTIVE, "truth phase known");
  }
  for (std::size_t i = 1; i < m.done_tasks.size(); ++i) {
    require(m.done_tasks[i - 1] < m.done_tasks[i], "truth done ids ascend");
  }
}

inline void dash_replan(const tcf_msg_MissionReplan& s) {
  if (dds::check_sample(s)) return;
  const dash::ReplanMsg m = dash::from_dds(s);
  require(m.plan_id >= 0 && m.step >= 0 && std::isfinite(m.runtime_s), "replan head");
  require(ids_ok(m.tasks_moved) && ids_ok(m.tasks_added) && ids_ok(m.tasks_cancelled) &&
              ids_ok(m.unallocatable),
          "replan ids in range");
}

inline void dash_reply(const tcf_msg_TaskRequestReply& s) {
  if (dds::check_sample(s)) return;
  const dash::RequestReplyMsg m = dash::from_dds(s);
  require(!m.request_id.empty() && m.request_id.size() <= 200, "reply id of 1..200 chars");
  require(m.robot_id >= -1 && m.step >= -1, "reply ids in range");
}

inline void dash_path(const tcf_msg_RobotPath& s) {
  if (dds::check_sample(s)) return;
  const dash::PathMsg m = dash::from_dds(s);
  require(m.robot_id >= 0 && m.step >= 0 && m.task_id >= -1, "path ids in range");
  require(m.waypoints.size() != 1 && m.waypoints.size() <= dds::kMaxSampleItems,
          "path empty or a polyline, bounded");
  for (const auto& p : m.waypoints) require(all_finite({p[0], p[1]}), "path finite");
}

}  // namespace tcf::fuzz
