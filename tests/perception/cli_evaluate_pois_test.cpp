// `tcf evaluate-pois` end to end: a hand-made report against hand-made ground truth, and
// bad input exits 2 with the reason.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct CliResult {
  int code = 0;
  std::string out;
};

CliResult run_cli(const std::string& args) {
  CliResult r;
  const std::string cmd = std::string(TCF_CLI_PATH) + " evaluate-pois " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) r.out.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST(CliEvaluatePois, HandMadeReport) {
  const fs::path dir = fs::temp_directory_path() / "tcf_perception_cli_test";
  fs::create_directories(dir);
  write(dir, "truth.yaml",
        "name: t\npois:\n  - {id: 1, tag_id: 1, position: [0, 0]}\n"
        "  - {id: 2, tag_id: 2, position: [4, 0]}\n  - {id: 3, tag_id: 3, position: [0, 9]}\n");
  // Estimates: 0.3-4-5 triangle error 0.5 for POI 1, 0.1 for POI 2, one far spurious.
  const fs::path report = write(dir, "report.json", R"({"scenario_file": "truth.yaml", "pois": [
      {"id": 0, "tag_id": 1, "position": [0.3, 0.4, 0], "observations": 5},
      {"id": 1, "tag_id": 2, "position": [4.1, 0, 0], "observations": 9},
      {"id": 2, "tag_id": 9, "position": [50, 50, 0], "observations": 3}]})");
  const CliResult r = run_cli(report.string() + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["pois"], 3);
  EXPECT_EQ(j["found"], 2);
  EXPECT_EQ(j["missed"], 1);
  EXPECT_EQ(j["spurious"], 1);
  EXPECT_NEAR(j["mean_error_m"].get<double>(), 0.3, 1e-12);
  EXPECT_NEAR(j["max_error_m"].get<double>(), 0.5, 1e-12);
  // Explicit ground truth overrides the report's scenario_file.
  write(dir, "truth2.yaml", "pois:\n  - {id: 7, tag_id: 1, position: [0.3, 0.4]}\n");
  const CliResult r2 = run_cli(report.string() + " " + (dir / "truth2.yaml").string() + " --json");
  ASSERT_EQ(r2.code, 0) << r2.out;
  const auto j2 = nlohmann::json::parse(r2.out);
  EXPECT_EQ(j2["found"], 1);
  EXPECT_EQ(j2["spurious"], 2);
  EXPECT_NEAR(j2["mean_error_m"].get<double>(), 0.0, 1e-12);
}

TEST(CliEvaluatePois, BadReportExits2WithTheReason) {
  const fs::path dir = fs::temp_directory_path() / "tcf_perception_cli_test";
  fs::create_directories(dir);
  const fs::path bad = write(dir, "bad.json", R"({"pois": [{"id": 1, "position": "x"}]})");
  const CliResult r = run_cli(bad.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("pois[0].position: must be [x, y] or [x, y, z]"), std::string::npos)
      << r.out;
  const fs::path no_truth = write(dir, "nt.json", R"({"pois": []})");
  const CliResult r2 = run_cli(no_truth.string());
  EXPECT_EQ(r2.code, 2);
  EXPECT_NE(r2.out.find("no scenario_file; give GROUND_TRUTH"), std::string::npos) << r2.out;
}

}  // namespace
