#include "tests/security/secure_harness.hpp"

#include <gtest/gtest.h>

namespace tcf::test {

using namespace std::chrono_literals;

std::string make_certs(const std::string& name, const std::vector<std::string>& extra) {
  const std::string dir = fresh_dir(name);
  std::vector<std::string> argv = {"/bin/bash", source_dir() + "/scripts/make-certs.sh",
                                   dir + "/certs", "--robots", "0,1"};
  for (const std::string& identity : extra) {
    argv.push_back("--identity");
    argv.push_back(identity);
  }
  const int code = run_command(argv, dir + "/make-certs.log", 60s);
  EXPECT_EQ(code, 0) << read_text(dir + "/make-certs.log");
  return dir + "/certs";
}

std::string secure_env(const std::string& certs, const std::string& identity,
                       const std::string& path) {
  const int code = run_command({"/bin/sh", "-c",
                                "bash '" + source_dir() + "/scripts/lib/dds_config.sh' --base '" +
                                    source_dir() + "/configs/dds/loopback.xml' --secure '" + certs +
                                    "' --identity " + identity + " > '" + path + "'"},
                               path + ".log", 30s);
  EXPECT_EQ(code, 0) << read_text(path + ".log");
  return "CYCLONEDDS_URI=file://" + path;
}

std::string forge_intruder(const std::string& certs, const std::string& name,
                           const std::string& permissive_ac) {
  const std::string dir = fresh_dir(name);
  std::vector<std::string> argv = {"/bin/bash", source_dir() + "/tests/security/forge_intruder.sh",
                                   certs, dir};
  if (!permissive_ac.empty()) argv.push_back(permissive_ac);
  EXPECT_EQ(run_command(argv, dir + "/forge.log", 60s), 0) << read_text(dir + "/forge.log");
  return dir;
}

void expect_injections_changed_nothing(const std::string& reference, const std::string& out) {
  for (const std::string label : {"sim", "coordinator", "r0", "r1"}) {
    const std::string log = read_text(out + "/logs/" + label + ".log");
    EXPECT_EQ(log.find("rejected"), std::string::npos) << label << ":\n" << log;
  }
  EXPECT_TRUE(read_text(reference + "/trajectory.jsonl") == read_text(out + "/trajectory.jsonl"))
      << "the mission changed";
  EXPECT_TRUE(read_json(out + "/report.json")["pois"].empty());
}

}  // namespace tcf::test
