// events:, poi_tasks: and the one-task reader parse_task_text / task_to_yaml.
#include <gtest/gtest.h>

#include "common/scenario/scenario_io.hpp"
#include "tests/scenario/input_error.hpp"

namespace tcf {
namespace {

namespace fs = std::filesystem;
using scenario_test::kOrigin;

const char* kBase = R"(name: requests
robots:
  - {id: 0, type: beta, start: [0, 0]}
  - {id: 1, type: alpha, start: [1, 0]}
tasks:
  - {id: 0, type: B, location: [1, 1]}
  - {id: 7, type: D, location: [2, 1], side_m: 0.5}
pois:
  - {id: 0, tag_id: 4, position: [3, 3, 0]}
)";

Scenario with(const std::string& extra) { return parse_scenario(kBase + extra, kOrigin); }

std::string message_of(const std::string& extra) {
  return scenario_test::message_of([&] { with(extra); });
}

TEST(Events, are_read_sorted_by_step_and_stable) {
  const Scenario s = with(
      "events: [{step: 900, cancel: 7}, {step: 500, add: {id: 100, type: B, location: [3, 4], "
      "height_m: 2}}, {step: 1200, fail: 1}, {step: 500, cancel: 100}]\n");
  ASSERT_EQ(s.events.size(), 4u);
  EXPECT_EQ(s.events[0].step, 500);
  EXPECT_EQ(s.events[0].kind, ScenarioEvent::Kind::kAdd);
  EXPECT_EQ(s.events[0].task.id, 100);
  EXPECT_EQ(*s.events[0].task.geometry.height_m, 2.0);
  EXPECT_EQ(s.events[0].task.location, Eigen::Vector3d(3, 4, 0));
  EXPECT_EQ(s.events[1].kind, ScenarioEvent::Kind::kCancel);  // same step: file order
  EXPECT_EQ(s.events[1].task_id, 100);
  EXPECT_EQ(s.events[2].step, 900);
  EXPECT_EQ(s.events[2].task_id, 7);
  EXPECT_EQ(s.events[3].kind, ScenarioEvent::Kind::kFail);
  EXPECT_EQ(s.events[3].robot_id, 1);
  EXPECT_FALSE(s.poi_tasks.has_value());
}

TEST(Events, an_add_may_depend_on_a_task_and_an_earlier_add) {
  const Scenario s = with(
      "events:\n  - {step: 3, add: {id: 50, type: E, location: [0, 1], prerequisites: [0]}}\n"
      "  - {step: 4, add: {id: 51, type: D, location: [0, 2], side_m: 1, prerequisites: [50]}}\n");
  EXPECT_EQ(s.events[1].task.prerequisites, std::vector<int>{50});
  EXPECT_DOUBLE_EQ(s.events[1].task.cost, 4.0);  // Table 6.1: 4 L, as for a tasks: entry
}

TEST(Events, name_the_line_and_key_of_a_bad_entry) {
  EXPECT_EQ(message_of("events:\n  - {step: 1.5, fail: 0}\n"),
            kOrigin.string() + ":11: events[0].step: expected an integer");
  EXPECT_EQ(message_of("events:\n  - {step: 2}\n"),
            kOrigin.string() + ":11: events[0]: expected exactly one of add, cancel, fail");
  EXPECT_EQ(message_of("events:\n  - {step: 2, add: {id: 7, type: B, location: [0, 0]}}\n"),
            kOrigin.string() + ":11: events[0].add.id: duplicate id 7 (a task or an earlier add)");
  EXPECT_EQ(message_of("events:\n  - {step: 2, add: {id: 8, type: B, location: [0, 0], "
                       "only_robots: [5]}}\n"),
            kOrigin.string() + ":11: events[0].add.only_robots: unknown robot id 5");
}

TEST(PoiTasks, default_first_id_is_the_next_thousand_above_every_task_and_add) {
  EXPECT_EQ(with("poi_tasks: {}\n").poi_tasks->first_task_id, 1000);
  const Scenario s = with(
      "events: [{step: 1, add: {id: 2000, type: F, location: [0, 0]}}]\n"
      "poi_tasks: {type: C, side_m: 4, swath_m: 0.8, min_observations: 5, relocate_m: 0.25}\n");
  ASSERT_TRUE(s.poi_tasks.has_value());
  EXPECT_EQ(s.poi_tasks->first_task_id, 3000);
  EXPECT_EQ(s.poi_tasks->type, TaskType::kC);
  EXPECT_EQ(s.poi_tasks->min_observations, 5);
  EXPECT_DOUBLE_EQ(s.poi_tasks->relocate_m, 0.25);
  EXPECT_DOUBLE_EQ(s.poi_tasks->cost, 4.0 * 4.0 / 0.8 + 4.0);  // eq. 4.35: 24
}

TEST(PoiTasks, cost_is_checked_like_a_task_entry) {
  EXPECT_EQ(message_of("poi_tasks: {type: D, side_m: 1, cost: 3}\n"),
            kOrigin.string() + ":10: poi_tasks.cost: 3 disagrees with the geometry, which gives 4");
  EXPECT_EQ(message_of("poi_tasks: {type: D}\n"),
            kOrigin.string() + ":10: poi_tasks: no 'cost' and no 'side_m' to compute it from");
}

TEST(Requests, round_trip_through_the_writer) {
  const Scenario original = with(
      "events: [{step: 500, add: {id: 100, type: C, location: [3, 4, 1.5], side_m: 2, "
      "swath_m: 0.3, height_m: 2, prerequisites: [0], only_robots: [1]}}, {step: 900, cancel: 7},"
      " {step: 1200, fail: 1}]\npoi_tasks: {type: B, height_m: 1.25, heading_rad: 0.1, "
      "first_task_id: 5000, relocate_m: 0.05}\n");
  const std::string yaml = to_yaml(original);
  const Scenario again = parse_scenario(yaml, kOrigin);
  ASSERT_EQ(again.events.size(), original.events.size()) << yaml;
  for (std::size_t i = 0; i < original.events.size(); ++i) {
    EXPECT_EQ(again.events[i].step, original.events[i].step);
    EXPECT_EQ(again.events[i].kind, original.events[i].kind);
    EXPECT_EQ(again.events[i].task, original.events[i].task);
    EXPECT_EQ(again.events[i].task_id, original.events[i].task_id);
    EXPECT_EQ(again.events[i].robot_id, original.events[i].robot_id);
  }
  ASSERT_TRUE(again.poi_tasks.has_value());
  EXPECT_EQ(again.poi_tasks->type, TaskType::kB);
  EXPECT_EQ(again.poi_tasks->geometry, original.poi_tasks->geometry);
  EXPECT_EQ(again.poi_tasks->first_task_id, 5000);
  EXPECT_EQ(again.poi_tasks->relocate_m, 0.05);
  EXPECT_EQ(again.poi_tasks->min_observations, 3);
  EXPECT_EQ(again.tasks, original.tasks);
}

TEST(ParseTaskText, reads_like_a_tasks_entry) {
  const Scenario s = with("");
  const Task t = parse_task_text("{id: 100, type: B, location: [3, 4], height_m: 2}", s);
  EXPECT_EQ(t.id, 100);
  EXPECT_EQ(t.type, TaskType::kB);
  EXPECT_EQ(t.location, Eigen::Vector3d(3, 4, 0));
  EXPECT_EQ(*t.geometry.height_m, 2.0);
  EXPECT_EQ(t.cost, 0.0);
  EXPECT_DOUBLE_EQ(parse_task_text("{id: 3, type: D, location: [0, 0], side_m: 0.7}", s).cost, 2.8);
  // The id is the caller's business: 7 is already a task of the scenario.
  EXPECT_EQ(parse_task_text("{id: 7, type: F, location: [1, 1]}", s).id, 7);
}

TEST(ParseTaskText, gives_file_less_key_reason_messages) {
  const Scenario s = with("");
  auto message = [&](const std::string& text) {
    return scenario_test::message_of([&] { parse_task_text(text, s); });
  };
  EXPECT_EQ(message("{id: 1, type: Q, location: [3, 4]}"), "task.type: unknown task type 'Q'");
  EXPECT_EQ(message("{id: 1, type: B, location: 3}"),
            "task.location: expected [x, y] or [x, y, z]");
  EXPECT_EQ(message("{id: 1, type: B}"), "task.location: missing key");
  EXPECT_EQ(message("{id: 1, type: B, location: [0, 0], colour: red}"), "task.colour: unknown key");
  EXPECT_EQ(message("{id: 1, type: C, location: [0, 0], side_m: 2}"),
            "task: no 'cost' and no 'swath_m' to compute it from");
  EXPECT_EQ(message("{id: 1, type: B, location: [0, 0], prerequisites: [1]}"),
            "task.prerequisites: task 1 lists itself");
  EXPECT_EQ(message("{id: 1, type: B, location: [0, 0], only_robots: [9]}"),
            "task.only_robots: unknown robot id 9");
  EXPECT_EQ(message("[1, 2]"), "task: expected a mapping");
  EXPECT_EQ(message("{id: 1, type: B, location: [0, 0]"), "task: end of map flow not found");
  EXPECT_EQ(message("{id: 9,[-4.95, 3.92], cost: 0}"), "task: expected a key name");
}

TEST(ParseTaskText, reads_back_what_task_to_yaml_writes) {
  const Scenario s = load_scenario(fs::path(TCF_SOURCE_DIR) / "configs/scenarios/16T-3R.yaml");
  for (const Task& task : s.tasks) {
    const std::string line = task_to_yaml(task);
    EXPECT_EQ(line.find('\n'), std::string::npos);
    EXPECT_EQ(parse_task_text(line, s), task) << line;
  }
  Task odd;
  odd.id = 12;
  odd.type = TaskType::kB;
  odd.location = Eigen::Vector3d(0.1, -1.0 / 3.0, 1e-7);
  odd.geometry.heading_rad = 3.141592653589793;
  odd.geometry.width_m = 0.3;
  odd.prerequisites = {1, 2};
  odd.cost = 1.5;
  EXPECT_EQ(parse_task_text(task_to_yaml(odd), s), odd) << task_to_yaml(odd);
}

}  // namespace
}  // namespace tcf
