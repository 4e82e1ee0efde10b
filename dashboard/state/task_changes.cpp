#include "dashboard/state/task_changes.hpp"

#include <fmt/format.h>

#include <cctype>
#include <map>

namespace tcf::dash {
namespace {

/// For one list of a replan (tasks_added, ...): task id -> the replan that lists it; the
/// first such replan when `first`, else the latest.
using ReplanList = std::vector<int> ReplanMsg::*;
std::map<int, const ReplanMsg*> index_by(const DashboardState& state, ReplanList list, bool first) {
  std::map<int, const ReplanMsg*> out;
  for (const auto& [plan, r] : state.replans()) {
    for (const int id : r.*list) {
      if (!first || out.count(id) == 0) out[id] = &r;
    }
  }
  return out;
}

const ReplanMsg* find(const std::map<int, const ReplanMsg*>& index, int id) {
  const auto it = index.find(id);
  return it == index.end() ? nullptr : it->second;
}

/// The robot the task had before its current one, in the order of the plans that held it.
int previous_robot(const TaskEntry& t, const std::vector<int>& history) {
  if (t.robot < 0 || history.empty()) return -1;
  if (history.back() != t.robot) return history.back();
  return history.size() >= 2 ? history[history.size() - 2] : -1;
}

/// The first plan is complete when every robot holding a sequence was seen with one of the
/// lowest plan id, and no re-plan has that id (a dashboard that joined after a re-plan
/// only sees the robots' newest sequences, and must not call their tasks added).
bool first_plan_complete(const DashboardState& state) {
  const int first = state.first_plan_id();
  if (first <= 0 || state.replans().count(first) != 0) return false;
  for (const auto& [id, r] : state.robots()) {
    if (r.plan_id <= 0) continue;
    if (r.plan_id == first) continue;
    bool held_first = false;
    for (const auto& [task_id, t] : state.tasks()) {
      const auto at = t.robot_by_plan.find(first);
      if (at != t.robot_by_plan.end() && at->second == id) {
        held_first = true;
        break;
      }
    }
    if (!held_first) return false;
  }
  return true;
}

std::string at_step(const ReplanMsg* r, int task_id, const char* word) {
  if (r == nullptr) return "";
  return fmt::format(" {} step {} ({})", word, r->step, reason_for_task(r->reason, task_id));
}

}  // namespace

std::string reason_for_task(const std::string& reason, int task_id) {
  const std::string name = fmt::format("task {}", task_id);
  std::size_t begin = 0;
  while (begin <= reason.size()) {
    std::size_t end = reason.find("; ", begin);
    if (end == std::string::npos) end = reason.size();
    const std::string part = reason.substr(begin, end - begin);
    for (std::size_t at = part.find(name); at != std::string::npos; at = part.find(name, at + 1)) {
      const std::size_t after = at + name.size();
      if (after == part.size() || !std::isdigit(static_cast<unsigned char>(part[after]))) {
        return part;
      }
    }
    begin = end + 2;
  }
  return reason;
}

void annotate_task_changes(const DashboardState& state, std::vector<TaskRow>& rows) {
  const auto added_by = index_by(state, &ReplanMsg::tasks_added, true);
  const auto moved_by = index_by(state, &ReplanMsg::tasks_moved, false);
  const auto cancelled_by = index_by(state, &ReplanMsg::tasks_cancelled, false);
  const auto unallocatable_by = index_by(state, &ReplanMsg::unallocatable, false);
  const bool first_known = first_plan_complete(state);
  // Accepted replies by task: a requested task that no robot can take says why there.
  std::map<int, const RequestReplyMsg*> reply_of;
  for (const RequestReplyMsg& r : state.replies()) {
    if (r.accepted) reply_of[r.task_id] = &r;
  }
  for (TaskRow& row : rows) {
    const TaskEntry& t = state.tasks().at(row.id);
    for (const auto& [plan, robot] : t.robot_by_plan) {
      if (row.robots.empty() || row.robots.back() != robot) row.robots.push_back(robot);
    }
    row.previous_robot = previous_robot(t, row.robots);
    std::vector<std::string> parts;

    const ReplanMsg* added = find(added_by, t.id);
    row.added = added != nullptr || (first_known && !t.from_scenario && !t.robot_by_plan.empty() &&
                                     t.robot_by_plan.begin()->first > state.first_plan_id());
    if (added != nullptr) row.added_step = added->step;
    if (row.added) parts.push_back("added" + at_step(added, t.id, "at"));

    const ReplanMsg* moved = find(moved_by, t.id);
    if (row.previous_robot >= 0) {
      parts.push_back(fmt::format("moved from r{}", row.previous_robot) +
                      at_step(moved, t.id, "at"));
    } else if (moved != nullptr) {
      parts.push_back("moved" + at_step(moved, t.id, "at"));
    }

    const ReplanMsg* stuck = find(unallocatable_by, t.id);
    const bool closed = t.state == TaskState::kDone || t.state == TaskState::kCancelled;
    row.unallocatable = stuck != nullptr && t.plan_id < stuck->plan_id && !closed;
    if (row.unallocatable) {
      const auto reply = reply_of.find(t.id);
      const std::string prefix = "accepted but unallocatable: ";
      std::string why = reason_for_task(stuck->reason, t.id);
      if (reply != reply_of.end() && reply->second->reason.rfind(prefix, 0) == 0) {
        why = reply->second->reason.substr(prefix.size());
      }
      parts.push_back(fmt::format("unallocatable since step {} ({})", stuck->step, why));
    }

    if (t.state == TaskState::kCancelled) {
      const ReplanMsg* cancelled = find(cancelled_by, t.id);
      const auto reply = reply_of.find(t.id);
      if (cancelled != nullptr) {
        parts.push_back("cancelled" + at_step(cancelled, t.id, "at"));
      } else if (reply != reply_of.end()) {
        parts.push_back(fmt::format("cancelled at step {} (request {})", reply->second->step,
                                    reply->second->request_id));
      } else {
        parts.push_back("cancelled");
      }
    }
    for (const std::string& p : parts) row.change += (row.change.empty() ? "" : "; ") + p;
  }
}

}  // namespace tcf::dash
