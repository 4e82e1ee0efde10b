#include "common/scenario/scenario_validate.hpp"

#include <fmt/format.h>

#include <map>
#include <set>

#include "common/core/error.hpp"

namespace tcf {
namespace {

[[noreturn]] void fail(const SourceLines& lines, int line, const std::string& key,
                       const std::string& reason) {
  throw InputError(fmt::format("{}:{}: {}: {}", lines.file, line, key, reason));
}

int line_of(const std::vector<int>& lines, std::size_t index) {
  return index < lines.size() ? lines[index] : 0;
}

template <typename Item>
void check_unique_ids(const std::vector<Item>& items, const std::vector<int>& item_lines,
                      const SourceLines& lines, const char* list) {
  std::map<int, std::size_t> seen;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const auto [it, inserted] = seen.emplace(items[i].id, i);
    if (!inserted) {
      fail(lines, line_of(item_lines, i), fmt::format("{}[{}].id", list, i),
           fmt::format("duplicate id {} (also {}[{}])", items[i].id, list, it->second));
    }
  }
}

/// Depth-first search for a prerequisite cycle; returns a task index on it or -1.
int find_cycle(const Scenario& scenario, std::vector<std::vector<int>>& order_out) {
  const std::size_t n = scenario.tasks.size();
  std::vector<std::vector<int>> prereq(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int id : scenario.tasks[i].prerequisites) prereq[i].push_back(scenario.task_index(id));
  }
  std::vector<int> state(n, 0);  // 0 new, 1 on stack, 2 done
  std::vector<std::pair<int, std::size_t>> stack;
  for (std::size_t start = 0; start < n; ++start) {
    if (state[start]) continue;
    stack.push_back({static_cast<int>(start), 0});
    state[start] = 1;
    while (!stack.empty()) {
      auto& [node, next] = stack.back();
      if (next < prereq[node].size()) {
        const int child = prereq[node][next++];
        if (state[child] == 1) return child;
        if (state[child] == 0) {
          state[child] = 1;
          stack.push_back({child, 0});
        }
      } else {
        state[node] = 2;
        stack.pop_back();
      }
    }
  }
  order_out = prereq;
  return -1;
}

}  // namespace

std::optional<FieldProblem> task_reference_problem(const Task& task, const Scenario& scenario,
                                                   const std::function<bool(int)>& task_exists) {
  for (int id : task.prerequisites) {
    if (id == task.id)
      return FieldProblem{"prerequisites", fmt::format("task {} lists itself", id)};
    if (!task_exists(id))
      return FieldProblem{"prerequisites", fmt::format("unknown task id {}", id)};
  }
  for (int id : task.only_robots) {
    if (scenario.robot_index(id) < 0) {
      return FieldProblem{"only_robots", fmt::format("unknown robot id {}", id)};
    }
  }
  return std::nullopt;
}

void validate_scenario(const Scenario& scenario, const SourceLines& lines) {
  if (scenario.robots.empty()) fail(lines, lines.robots_line, "robots", "no robots");
  check_unique_ids(scenario.robots, lines.robot_lines, lines, "robots");
  check_unique_ids(scenario.tasks, lines.task_lines, lines, "tasks");
  check_unique_ids(scenario.pois, lines.poi_lines, lines, "pois");
  std::set<int> tag_ids;
  for (std::size_t i = 0; i < scenario.pois.size(); ++i) {
    if (!tag_ids.insert(scenario.pois[i].tag_id).second) {
      fail(lines, line_of(lines.poi_lines, i), fmt::format("pois[{}].tag_id", i),
           fmt::format("duplicate tag_id {}", scenario.pois[i].tag_id));
    }
  }
  const auto known = [&](int id) { return scenario.task_index(id) >= 0; };
  for (std::size_t i = 0; i < scenario.tasks.size(); ++i) {
    if (const auto problem = task_reference_problem(scenario.tasks[i], scenario, known)) {
      fail(lines, line_of(lines.task_lines, i), fmt::format("tasks[{}].{}", i, problem->key),
           problem->reason);
    }
  }
  std::vector<std::vector<int>> unused;
  const int on_cycle = find_cycle(scenario, unused);
  if (on_cycle >= 0) {
    fail(lines, line_of(lines.task_lines, static_cast<std::size_t>(on_cycle)),
         fmt::format("tasks[{}].prerequisites", on_cycle),
         fmt::format("prerequisites form a cycle through task {}",
                     scenario.tasks[static_cast<std::size_t>(on_cycle)].id));
  }
}

}  // namespace tcf
