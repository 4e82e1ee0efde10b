#pragma once
// JSON views of the dashboard state: the tables, the map (robots, tasks, routes as objects),
// their snapshot (the web page gets the compact frames of web_frames.hpp), and the final state in
// the keys of the coordinator's mission report (report.json), so the two can be compared key by
// key.
#include <nlohmann/json.hpp>

#include "dashboard/state/dashboard_state.hpp"
#include "dashboard/state/tables.hpp"

namespace tcf::dash {

/// The mission row: plan_id, state, scenario, algorithm, task counts, step, time_s,
/// makespans, total_cost_m, min_separation_m (null until known), finished, reason, re-plan
/// counts.
nlohmann::json mission_json(const MissionRow& mission);
/// A re-plan in the IDL's field names (the report's replans use the same).
nlohmann::json replan_json(const ReplanMsg& replan);
/// {request_id, accepted, task_id, plan_id, robot, step, reason}.
nlohmann::json reply_json(const RequestReplyMsg& reply);

/// {"mission": {...}, "robots": [...], "tasks": [...], "pois": [...], "replans": [...],
/// "replies": [...]}; unknown values are null.
nlohmann::json tables_json(const Tables& tables);

/// Geometry for the map: robots (pose, heading, safety and body radius, colour, trail),
/// tasks (location, type, robot, order, state, path while performing), POIs (fused and
/// per-robot estimates, ground truth), and the bounds of everything, metres.
nlohmann::json map_json(const DashboardState& state);

/// {"version": n, "tables": tables_json, "map": map_json}.
nlohmann::json snapshot_json(const DashboardState& state);

/// The final state in report.json's keys: scenario, algorithm, completed, steps, dt_s,
/// makespan_s, min_separation_m, lost_robots, tasks_total, tasks_done,
/// robots [{id, type, sequence, planned_usage, actual_usage, travelled_m, tasks_done, lost}],
/// tasks [{id, robot, state, start_step, finish_step, assigned_to}],
/// pois [{tag_id, x, y, z, observations}], replans [{plan_id, step, reason, tasks_moved,
/// tasks_added, tasks_cancelled, unallocatable, runtime_s}],
/// requests [{request_id, accepted, task_id, plan_id, robot, step, reason}].
nlohmann::json final_state_json(const DashboardState& state);

}  // namespace tcf::dash
