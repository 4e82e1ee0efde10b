#pragma once
// What the coordinator's re-plans did to each task, for the task table: the robots it was
// given to, the previous one when it was re-assigned, whether it was added after the first
// plan (a request, a scripted event, a POI found by a UAV), cancelled or left unallocatable,
// and a one-line account of it with the steps and reasons of the re-plans (mission/replan).
#include <vector>

#include "dashboard/state/dashboard_state.hpp"
#include "dashboard/state/tables.hpp"

namespace tcf::dash {

/// Fills robots, previous_robot, added, added_step, unallocatable and change of every row
/// (rows by task id, as make_tables builds them from state.tasks()).
void annotate_task_changes(const DashboardState& state, std::vector<TaskRow>& rows);

/// The "; "-separated part of a re-plan reason that names task `task_id` ("task 100", not
/// "task 1000"), else the whole reason.
std::string reason_for_task(const std::string& reason, int task_id);

}  // namespace tcf::dash
