// Inputs that must never crash: odd but readable names round-trip through the writer, and
// files that are no text files are refused with a message instead of read.
#include <gtest/gtest.h>

#include "common/scenario/scenario_io.hpp"
#include "common/scenario/yaml_reader.hpp"
#include "tests/scenario/input_error.hpp"

namespace tcf {
namespace {

namespace fs = std::filesystem;
using scenario_test::kOrigin;
using scenario_test::message_of;

TEST(ScenarioInputs, names_that_need_quotes_round_trip) {
  Scenario s =
      parse_scenario("name: x\nrobots: [{id: 0, type: beta, start: [0, 0]}]\ntasks: []\n", kOrigin);
  for (const std::string name :
       {"a: b # c", "\"quoted\" \\ back", "tab\there\x01", "null", "-m2", "16T-3R", "Grüße"}) {
    s.name = name;
    const std::string yaml = to_yaml(s);
    EXPECT_EQ(parse_scenario(yaml, kOrigin).name, name) << yaml;
  }
  s.name = "16T-3R";
  EXPECT_EQ(to_yaml(s).rfind("name: 16T-3R\n", 0), 0u);  // plain where plain reads back
}

TEST(ScenarioInputs, an_empty_mission_is_tasks_brackets) {
  const std::string robots = "name: x\nrobots: [{id: 0, type: beta, start: [0, 0]}]\n";
  EXPECT_TRUE(parse_scenario(robots + "tasks: []\n", kOrigin).tasks.empty());
  // yaml-cpp marks an empty value at the line after its key.
  EXPECT_EQ(message_of([&] { parse_scenario(robots + "tasks:\n", kOrigin); }),
            kOrigin.string() + ":4: tasks: missing key (an empty mission is written 'tasks: []')");
}

TEST(ScenarioInputs, a_missing_table_is_named_at_the_scenario_line) {
  EXPECT_EQ(
      message_of([&] {
        parse_scenario(
            "name: x\nrobots: [{id: 0, type: beta, start: [0, 0]}]\ntasks: []\n"
            "robot_types: ../nope/robot_types.yaml\n",
            kOrigin);
      }),
      kOrigin.string() + ":4: robot_types: cannot read '../nope/robot_types.yaml': no such file");
}

TEST(ScenarioInputs, files_that_are_not_text_files_are_refused) {
  EXPECT_EQ(message_of([] { read_text_file("/dev/zero"); }),
            "/dev/zero: cannot read file (no such regular file)");
  const std::string folder = fs::temp_directory_path().string();
  EXPECT_EQ(message_of([&] { read_text_file(folder); }),
            folder + ": cannot read file (no such regular file)");
  EXPECT_EQ(message_of([] { load_scenario("/dev/null/x.yaml"); }),
            "/dev/null/x.yaml: cannot read file (no such regular file)");
}

}  // namespace
}  // namespace tcf
