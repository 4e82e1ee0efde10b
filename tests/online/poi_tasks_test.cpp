// POIs the UAVs find become tasks for ground robots: 16T-3R-2UGV (16T-3R plus two UGVs,
// poi_tasks: {type: F}): every one of the 30 tags becomes one type F task, done by a
// ground robot, at the fused estimate within 0.1 m of the tag.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "common/scenario/scenario_io.hpp"
#include "tests/dds_domains.hpp"
#include "tests/online/online_harness.hpp"

namespace tcf::test {
namespace {

TEST(PoiTasks, EveryTagBecomesAGroundTaskDoneNearIt) {
  const std::string out = fresh_dir("poi_tasks_2ugv");
  ASSERT_EQ(run_launcher(scenario_path("16T-3R-2UGV"), out, domain::kPoiTasks, {}, 280.0), 0)
      << read_text(out + ".launch.log");
  const nlohmann::json report = read_json(out + "/report.json");
  const Scenario scenario = load_scenario(scenario_path("16T-3R-2UGV"));
  expect_sound_mission(scenario, out, report);
  std::set<int> tags;
  int poi_tasks = 0;
  for (const auto& task : report["tasks"]) {
    if (task["source"] != "poi") continue;
    ++poi_tasks;
    EXPECT_EQ(task["type"], "F");
    EXPECT_EQ(task["state"], "done") << task;
    const int robot = task["robot"].get<int>();
    EXPECT_TRUE(robot == 3 || robot == 4) << "task " << task["id"] << " done by " << robot;
    ASSERT_TRUE(task.contains("location_error_m")) << task;
    EXPECT_LE(task["location_error_m"].get<double>(), 0.1) << task;
    const int tag = task["source_tag"].get<int>();
    EXPECT_EQ(task["id"].get<int>(), 1000 + tag);
    tags.insert(tag);
  }
  EXPECT_EQ(poi_tasks, 30);
  EXPECT_EQ(tags.size(), 30u);
  EXPECT_EQ(report["tasks"].size(), 46u);
  EXPECT_FALSE(report["replans"].empty());
}

}  // namespace
}  // namespace tcf::test
