// The thesis CSV task lists convert to the same model as the transcribed YAML scenarios.
#include <gtest/gtest.h>

#include "common/core/error.hpp"
#include "common/scenario/scenario_io.hpp"

namespace tcf {
namespace {

namespace fs = std::filesystem;
const fs::path kCsvDir = fs::path(TCF_SOURCE_DIR) / "tests/data/csv";

void expect_same_tasks_and_robots(const Scenario& a, const Scenario& b) {
  ASSERT_EQ(a.tasks.size(), b.tasks.size());
  for (std::size_t i = 0; i < a.tasks.size(); ++i) {
    EXPECT_EQ(a.tasks[i].id, b.tasks[i].id);
    EXPECT_EQ(a.tasks[i].type, b.tasks[i].type);
    EXPECT_EQ(a.tasks[i].location, b.tasks[i].location);
    EXPECT_EQ(a.tasks[i].cost, b.tasks[i].cost);
    EXPECT_EQ(a.tasks[i].prerequisites, b.tasks[i].prerequisites);
  }
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    EXPECT_EQ(a.robots[i].id, b.robots[i].id);
    EXPECT_EQ(a.robots[i].type, b.robots[i].type);
    EXPECT_EQ(a.robots[i].start, b.robots[i].start);
    EXPECT_EQ(a.robots[i].capacity, b.robots[i].capacity);
  }
}

TEST(ThesisCsv, converts_6T_2R_like_tables_a11_a12) {
  const Scenario csv = load_thesis_csv(kCsvDir / "6T-2R_tasks.csv", kCsvDir / "6T-2R_robots.csv");
  const Scenario yaml = load_scenario(fs::path(TCF_SOURCE_DIR) / "configs/scenarios/6T-2R.yaml");
  expect_same_tasks_and_robots(csv, yaml);
  EXPECT_EQ(csv.robots[0].type, RobotType::kBeta);  // written as the Greek letter
}

TEST(ThesisCsv, converts_11T_2R_with_quoted_prerequisite_lists) {
  const Scenario csv = load_thesis_csv(kCsvDir / "11T-2R_tasks.csv", kCsvDir / "11T-2R_robots.csv");
  const Scenario yaml = load_scenario(fs::path(TCF_SOURCE_DIR) / "configs/scenarios/11T-2R.yaml");
  expect_same_tasks_and_robots(csv, yaml);
  EXPECT_EQ(csv.tasks[7].prerequisites, (std::vector<int>{5, 6}));
}

TEST(ThesisCsv, names_file_line_and_column_of_a_bad_cell) {
  try {
    load_thesis_csv(kCsvDir / "bad_prerequisite_tasks.csv", kCsvDir / "6T-2R_robots.csv");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_prerequisite_tasks.csv:3: prerequisites:"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace tcf
