#include "common/scenario/scenario_requests.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "common/scenario/scenario_validate.hpp"
#include "common/scenario/task_yaml.hpp"

namespace tcf {
namespace {

struct ReadEvent {
  ScenarioEvent event;
  YamlField field;  ///< the entry, for messages
};

ScenarioEvent read_event(const YamlField& field) {
  field.expect_map({"step"}, {"add", "cancel", "fail"});
  const int kinds = field.has("add") + field.has("cancel") + field.has("fail");
  if (kinds != 1) field.fail("expected exactly one of add, cancel, fail");
  ScenarioEvent event;
  event.step = field.child("step").as_int64();
  if (field.has("add")) {
    event.kind = ScenarioEvent::Kind::kAdd;
    event.task = read_task(field.child("add"));
  } else if (field.has("cancel")) {
    event.kind = ScenarioEvent::Kind::kCancel;
    event.task_id = field.child("cancel").as_int();
  } else {
    event.kind = ScenarioEvent::Kind::kFail;
    event.robot_id = field.child("fail").as_int();
  }
  return event;
}

/// Reads `events:`, sorted by step, checked in the order they apply; returns every task id
/// of the scenario and its adds.
std::set<int> read_events(const YamlField& root, Scenario& scenario) {
  std::set<int> ids;
  for (const Task& task : scenario.tasks) ids.insert(task.id);
  if (!root.has("events")) return ids;
  const YamlField list = root.child("events");
  list.expect_sequence();
  std::vector<ReadEvent> events;
  for (std::size_t i = 0; i < list.node.size(); ++i) {
    const YamlField entry = list.element(i);
    events.push_back({read_event(entry), entry});
  }
  // Sorted through indices: assigning a YAML::Node (as sorting the entries would) rebinds
  // the document's nodes, not the handle.
  std::vector<std::size_t> order(events.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return events[a].event.step < events[b].event.step;
  });
  const auto known = [&](int id) { return ids.count(id) > 0; };
  for (const std::size_t index : order) {
    const ReadEvent& read = events[index];
    const ScenarioEvent& event = read.event;
    switch (event.kind) {
      case ScenarioEvent::Kind::kAdd: {
        const YamlField add = read.field.child("add");
        if (known(event.task.id)) {
          add.child("id").fail(
              fmt::format("duplicate id {} (a task or an earlier add)", event.task.id));
        }
        if (const auto problem = task_reference_problem(event.task, scenario, known)) {
          add.child(problem->key).fail(problem->reason);
        }
        ids.insert(event.task.id);
        break;
      }
      case ScenarioEvent::Kind::kCancel:
        if (!known(event.task_id)) {
          read.field.child("cancel").fail(
              fmt::format("unknown task id {} (not a task nor added before step {})", event.task_id,
                          event.step));
        }
        break;
      case ScenarioEvent::Kind::kFail:
        if (scenario.robot_index(event.robot_id) < 0) {
          read.field.child("fail").fail(fmt::format("unknown robot id {}", event.robot_id));
        }
        break;
    }
    scenario.events.push_back(event);
  }
  return ids;
}

PoiTaskRule read_poi_tasks(const YamlField& field, const Scenario& scenario,
                           const std::set<int>& ids) {
  field.expect_map({}, {"type", "min_observations", "relocate_m", "first_task_id", "cost",
                        TCF_TASK_GEOMETRY_KEYS});
  PoiTaskRule rule;
  if (field.has("type")) rule.type = read_task_type(field.child("type"));
  if (field.has("min_observations")) {
    rule.min_observations = field.child("min_observations").as_int(1);
  }
  if (field.has("relocate_m")) {
    const YamlField relocate = field.child("relocate_m");
    rule.relocate_m = relocate.as_number();
    if (rule.relocate_m <= 0.0) relocate.fail(fmt::format("must be > 0, got {}", rule.relocate_m));
  }
  rule.geometry = read_task_geometry(field);
  rule.cost = read_task_cost(field, rule.type, rule.geometry);
  if (field.has("first_task_id")) {
    rule.first_task_id = field.child("first_task_id").as_int();
  } else {
    const int max_id = ids.empty() ? 0 : *ids.rbegin();
    rule.first_task_id = (max_id / 1000 + 1) * 1000;
  }
  for (std::size_t i = 0; i < scenario.pois.size(); ++i) {
    const long long id = static_cast<long long>(rule.first_task_id) + scenario.pois[i].tag_id;
    if (id > 1000000000LL || ids.count(static_cast<int>(id))) {
      const YamlField where = field.has("first_task_id") ? field.child("first_task_id") : field;
      where.fail(fmt::format("tag {} (pois[{}]) would make task id {}, {}", scenario.pois[i].tag_id,
                             i, id, id > 1000000000LL ? "above 1e9" : "already a task id"));
    }
  }
  return rule;
}

}  // namespace

void read_scenario_requests(const YamlField& root, Scenario& scenario) {
  const std::set<int> ids = read_events(root, scenario);
  if (root.has("poi_tasks")) {
    scenario.poi_tasks = read_poi_tasks(root.child("poi_tasks"), scenario, ids);
  }
}

}  // namespace tcf
