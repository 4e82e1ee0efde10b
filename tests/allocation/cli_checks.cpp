// The `tcf allocate` and `tcf import-tsplib` commands, run as a user would: JSON keys and
// values, the readable table, determinism, and exit code 2 with a clear message on bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

const std::string kTcf = TCF_CLI_PATH;
const std::string kCoordinator = TCF_COORDINATOR_PATH;
const std::string kScenarios = std::string(TCF_SOURCE_DIR) + "/configs/scenarios/";
const std::string kEil51 = std::string(TCF_ALLOCATION_DATA_DIR) + "/eil51.tsp";

struct Outcome {
  int code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Outcome run_program(const std::string& program, const std::string& args) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("tcf_alloc_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto out = dir / "out", err = dir / "err";
  const int status =
      std::system((program + " " + args + " >" + out.string() + " 2>" + err.string()).c_str());
  Outcome r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

Outcome run(const std::string& args) { return run_program(kTcf, args); }

TEST(allocation_cli, allocate_json_has_the_documented_keys_and_table_3_5_values) {
  const Outcome r = run("allocate " + kScenarios +
                        "16T-3R.yaml --algorithm grdta --ignore prerequisites,suitability,capacity "
                        "--json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);  // exactly one JSON object
  for (const char* key : {"scenario", "algorithm", "objective", "objective_value", "total_cost",
                          "max_usage", "equality_index", "allocated_tasks", "unallocated", "robots",
                          "makespan_s", "iterations", "runtime_s"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["scenario"], "16T-3R");
  EXPECT_EQ(j["algorithm"], "grdta");
  EXPECT_LT(std::abs(j["objective_value"].get<double>() - 364.71), 0.01);  // Table 3.7
  EXPECT_EQ(j["robots"][1]["sequence"], nlohmann::json({13, 12, 14, 15, 5, 1, 0}));
  EXPECT_EQ(j["robots"][1]["id"], 1);
  EXPECT_LT(std::abs(j["robots"][1]["usage"].get<double>() - 105.30), 0.01);
  EXPECT_EQ(j["allocated_tasks"], 16);
  EXPECT_TRUE(j["unallocated"].empty());
}

TEST(allocation_cli, allocate_prints_a_table_without_json) {
  const Outcome r = run("allocate " + kScenarios + "6T-2R.yaml -a grdta --ignore suitability");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("objective F           27.85"), std::string::npos) << r.out;  // Table 6.10
  EXPECT_NE(r.out.find("2, 0, 5"), std::string::npos) << r.out;                      // Table 6.8
}

TEST(allocation_cli, allocate_same_seed_same_output) {
  const std::string args =
      "allocate " + kScenarios + "31T-6R50.yaml -a grdgenta --iterations 200 --seed 5 --json";
  const Outcome a = run(args), b = run(args);
  ASSERT_EQ(a.code, 0) << a.err;
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(ja["robots"], jb["robots"]);
  EXPECT_EQ(ja["iterations"], 200);
}

TEST(allocation_cli, bad_flags_exit_2_with_a_message) {
  const std::string file = kScenarios + "6T-2R.yaml";
  struct Case {
    std::string args;
    std::string message;
  };
  for (const Case& c : std::initializer_list<Case>{
           {"allocate " + file + " --algorithm foo", "--algorithm: foo not in"},
           {"allocate " + file + " -a grdta --ignore bar", "--ignore: unknown constraint 'bar'"},
           {"allocate " + file + " -a grdta --objective fast", "--objective: fast not in"},
           {"allocate " + file + " -a grdta --iterations -3", "--iterations"},
           {"allocate " + file, "--algorithm is required"},
           {"allocate /no/such.yaml -a grdta", "/no/such.yaml"},
           {"import-tsplib " + kEil51, "--robots is required"},
           {"import-tsplib " + kEil51 + " --robots 2 --encoding other", "--encoding: other"},
       }) {
    const Outcome r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args;
    EXPECT_NE((r.err + r.out).find(c.message), std::string::npos) << c.args << "\n" << r.err;
  }
}

TEST(allocation_cli, import_tsplib_then_allocate_gives_the_thesis_greedy) {
  const auto yaml =
      std::filesystem::temp_directory_path() / ("eil51-m5-" + std::to_string(::getpid()) + ".yaml");
  const Outcome imported = run("import-tsplib " + kEil51 + " --robots 5 --encoding thesis");
  ASSERT_EQ(imported.code, 0) << imported.err;
  std::ofstream(yaml) << imported.out;
  const Outcome r = run("allocate " + yaml.string() + " -a grdta --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["scenario"], "eil51-m5");
  EXPECT_LT(std::abs(j["objective_value"].get<double>() - 799.22), 0.005);  // Table 3.3
  std::filesystem::remove(yaml);
}

TEST(allocation_cli, import_tsplib_names_file_and_line_of_bad_input) {
  const auto bad =
      std::filesystem::temp_directory_path() / ("bad-" + std::to_string(::getpid()) + ".tsp");
  std::ofstream(bad) << "NAME : x\nTYPE : TSP\nDIMENSION : 2\nEDGE_WEIGHT_TYPE : EUC_2D\n"
                        "NODE_COORD_SECTION\n1 0 0\n2 zero 1\n";
  const Outcome r = run("import-tsplib " + bad.string() + " --robots 2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(bad.string() + ":7: NODE_COORD_SECTION"), std::string::npos) << r.err;
  std::filesystem::remove(bad);
}

}  // namespace

// A world with obstacles: tcf allocate prints the plan the coordinator flies (the same
// planned path lengths, the same objective), and it is not the open plane's.
TEST(allocation_cli, allocate_on_obstacles_matches_the_coordinators_plan) {
  const std::string campus = kScenarios + "campus.yaml";
  const Outcome tcf = run("allocate " + campus + " -a grdgenta --json");
  ASSERT_EQ(tcf.code, 0) << tcf.err;
  const Outcome coordinator = run_program(kCoordinator, "--scenario " + campus + " --plan-only");
  ASSERT_EQ(coordinator.code, 0) << coordinator.err;
  const auto plan = nlohmann::json::parse(tcf.out);
  const auto line = nlohmann::json::parse(coordinator.out);
  EXPECT_EQ(plan["objective_value"].get<double>(), line["objective"].get<double>());
  EXPECT_EQ(plan["allocated_tasks"].get<int>(), line["allocated"].get<int>());
  EXPECT_EQ(plan["makespan_s"].get<double>(), line["planned_makespan_s"].get<double>());
}
