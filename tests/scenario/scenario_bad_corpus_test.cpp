// Every file of tests/data/bad is rejected with the message listed in expected.tsv, both by
// the library (load_scenario, then validate_environment as tcf validate calls it) and by
// `tcf validate` (exit code 2).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/core/error.hpp"
#include "common/environment/environment_validate.hpp"
#include "common/motion/task_waypoints.hpp"
#include "common/scenario/scenario_io.hpp"

namespace tcf {
namespace {

namespace fs = std::filesystem;

struct BadCase {
  std::string file;
  std::string message_end;
};

std::vector<BadCase> bad_cases() {
  std::ifstream in(fs::path(TCF_SOURCE_DIR) / "tests/data/bad/expected.tsv");
  std::vector<BadCase> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    cases.push_back({line.substr(0, tab), line.substr(tab + 1)});
  }
  return cases;
}

bool ends_with(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

TEST(BadCorpus, every_file_is_listed) {
  std::size_t yaml_files = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(TCF_SOURCE_DIR) / "tests/data/bad")) {
    yaml_files += entry.path().extension() == ".yaml";
  }
  EXPECT_EQ(bad_cases().size(), yaml_files);
  EXPECT_GE(yaml_files, 20u);
}

TEST(BadCorpus, library_rejects_each_with_its_message) {
  for (const BadCase& c : bad_cases()) {
    const fs::path path = fs::path(TCF_SOURCE_DIR) / "tests/data/bad" / c.file;
    try {
      const Scenario scenario = load_scenario(path);
      environment::validate_environment(scenario, motion::task_waypoints(scenario));
      ADD_FAILURE() << c.file << " was accepted";
    } catch (const InputError& e) {
      EXPECT_TRUE(ends_with(e.what(), c.message_end))
          << e.what() << "\n  expected end: " << c.message_end;
    }
  }
}

TEST(BadCorpus, cli_exits_2_with_the_message) {
  const fs::path out = fs::temp_directory_path() / "tcf_bad_corpus_stderr.txt";
  for (const BadCase& c : bad_cases()) {
    const fs::path path = fs::path(TCF_SOURCE_DIR) / "tests/data/bad" / c.file;
    const std::string command = std::string(TCF_BIN_DIR) + "/tcf validate '" + path.string() +
                                "' >/dev/null 2>'" + out.string() + "'";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), kExitBadInput) << c.file;
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    std::string message = text.str();
    while (!message.empty() && message.back() == '\n') message.pop_back();
    EXPECT_TRUE(ends_with(message, c.message_end)) << message;
  }
  fs::remove(out);
}

}  // namespace
}  // namespace tcf
