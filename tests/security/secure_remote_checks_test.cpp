// DDS Security against a modified middleware: an intruder with a valid identity and
// permissions of the fleet's CA that grant it nothing, whose access-control plugin
// (permissive_ac.c) allows every check of its own entities, creates the writers and readers
// its permissions refuse. The fleet's access control must refuse them as remote endpoints
// (check_remote_datawriter / check_remote_datareader): no sample reaches a validator, the
// eavesdropper reads nothing, the mission is byte-identical. DDS domains 150-151.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "tests/dds_domains.hpp"
#include "tests/security/secure_harness.hpp"

namespace tcf::test {
namespace {

using namespace std::chrono_literals;

// One refusal of a remote endpoint by a fleet process's access control, as Cyclone traces it:
// "Access control does not allow remote writer GUID: TOPIC denied by default rule(code: 145)".
struct Refusal {
  std::string endpoint;     // "writer" or "reader"
  std::string participant;  // GUID prefix of the remote endpoint's participant
  std::string topic;
};

std::vector<Refusal> refusals(const std::string& trace) {
  static const std::regex kLine(
      "Access control does not allow remote (writer|reader) ([0-9a-f]+:[0-9a-f]+:[0-9a-f]+):"
      "[0-9a-f]+: (\\S+) denied by default rule");
  std::vector<Refusal> found;
  std::istringstream in(trace);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (line.find("Access control") != std::string::npos && std::regex_search(line, m, kLine))
      found.push_back({m[1], m[2], m[3]});
  }
  return found;
}

// What tcf_inject_malformed --robot 0 writes.
const std::set<std::string> kInjectedTopics = {
    "sim/truth",      "r0/truth",        "r0/cmd_vel",          "r0/task_sequence",
    "fleet/state",    "fleet/announce",  "mission/task_status", "poi/estimates",
    "poi/detections", "sim/agent_hosts", "sim/host_cmd_vel"};

// The attacker's middleware skips its own permission checks: the intruder (valid identity and
// permissions of the fleet's CA, granted nothing) makes every writer of the injector, and a
// dashboard every reader, through permissive_ac.c (Cyclone's stock access control with the
// local checks allowed). Only the fleet's checks of remote endpoints (check_remote_datawriter,
// check_remote_datareader) stand between them and the fleet.
TEST(SecureRemoteChecks, FleetRefusesEndpointsAPermissiveMiddlewareCreated) {
  const std::string permissive_ac = TCF_PERMISSIVE_AC;
  if (permissive_ac.empty() || ::access(permissive_ac.c_str(), R_OK) != 0)
    GTEST_SKIP() << "no permissive access-control shim (tests/security/permissive_ac.c needs "
                    "Cyclone's libdds_security_ac.so, Debian package libddsc0debian)";
  const std::string certs = make_certs("security_permissive", {"intruder"});
  const std::string forged = forge_intruder(certs, "security_permissive_forged", permissive_ac);
  ASSERT_FALSE(::testing::Test::HasFailure());
  const std::string plain_out = fresh_dir("security_permissive_reference");
  ASSERT_EQ(run_launcher(scenario_path("6T-2R"), plain_out, domain::kSecureRemotePlain), 0);

  // The fleet's profile: loopback plus Cyclone's "trace" category into a file per process,
  // where a refused remote endpoint is logged (as a trace, not an error: its topic is
  // discovery-protected, so Cyclone keeps the name out of the error log).
  const std::string out = fresh_dir("security_permissive_fleet");
  std::filesystem::create_directories(out + "/trace");
  std::string profile = read_text(source_dir() + "/configs/dds/loopback.xml");
  profile.replace(profile.find("</Domain>"), 0,
                  "  <Tracing><Category>trace</Category><OutputFile>" + out +
                      "/trace/${CYCLONEDDS_PID}.log</OutputFile></Tracing>\n  ");
  std::ofstream(out + "/traced.xml") << profile;

  ProcessGroup group;
  const std::string intruder_env = "CYCLONEDDS_URI=file://" + forged + "/permissive.xml";
  const pid_t injector =
      group.start({TCF_INJECT_BIN, "--domain", std::to_string(domain::kSecureRemote), "--robot",
                   "0", "--linger-s", "60"},
                  out + "/inject_permissive.log", {intruder_env});
  const pid_t eavesdropper =
      group.start({bin_dir() + "/dashboard", "--domain", std::to_string(domain::kSecureRemote),
                   "--quiet", "--timeout-s", "90", "--record", out + "/eavesdropped.mcap"},
                  out + "/eavesdropper.log", {intruder_env});
  std::this_thread::sleep_for(1s);  // the injector's latched samples are waiting for readers
  // Paced (the trajectory does not depend on it): the fleet's handshakes with the intruders,
  // and so their refusals, happen while the mission runs, also on a loaded machine.
  const pid_t launcher =
      group.start(launcher_argv("6T-2R", out, domain::kSecureRemote,
                                {"--secure", certs, "--rate-hz", "100"}, 60),
                  out + ".launch.log", {"CYCLONEDDS_URI=file://" + out + "/traced.xml"});
  const std::optional<int> code = group.wait(launcher, 80s);
  std::ifstream pids(out + "/pids");
  std::map<pid_t, std::string> labels;
  std::string label;
  pid_t pid = 0;
  while (pids >> label >> pid) {
    labels[pid] = label;
    group.adopt(pid);
  }
  const bool injector_alive = group.running(injector);
  group.signal(eavesdropper, SIGTERM);  // it writes its recording and exits
  const std::optional<int> eavesdropper_code = group.wait(eavesdropper, 10s);
  group.kill_all();
  ASSERT_EQ(code, std::optional<int>(0)) << read_text(out + ".launch.log");

  // The shim worked: the intruders made every writer and reader their permissions refuse.
  const std::string injector_log = read_text(out + "/inject_permissive.log");
  EXPECT_TRUE(injector_alive) << injector_log;
  EXPECT_EQ(injector_log.find("Not Allowed By Security"), std::string::npos) << injector_log;
  for (const std::string& topic : kInjectedTopics) {
    EXPECT_NE(injector_log.find("permissive_ac: allowed writer " + topic + " "), std::string::npos)
        << topic << ":\n"
        << injector_log;
  }
  const std::string eavesdropper_log = read_text(out + "/eavesdropper.log");
  EXPECT_EQ(eavesdropper_code, std::optional<int>(0)) << eavesdropper_log;
  EXPECT_EQ(eavesdropper_log.find("Not Allowed By Security"), std::string::npos);
  EXPECT_NE(eavesdropper_log.find("permissive_ac: allowed reader sim/truth "), std::string::npos)
      << eavesdropper_log;
  // ... and read nothing: the fleet's writers never matched its readers.
  EXPECT_TRUE(mcap_topic_counts(out + "/eavesdropped.mcap").empty());

  // No sample reached a validator, and nothing changed.
  expect_injections_changed_nothing(plain_out, out);

  // The refusals are the fleet's own access control's, of the intruders' endpoints only.
  ASSERT_EQ(labels.size(), 4u) << read_text(out + "/pids");
  std::map<std::string, std::set<std::string>> writers;  // fleet process -> topics refused
  std::map<std::string, std::set<std::string>> readers;
  std::set<std::string> participants;
  for (const auto& [fleet_pid, name] : labels) {
    for (const Refusal& r :
         refusals(read_text(out + "/trace/" + std::to_string(fleet_pid) + ".log"))) {
      (r.endpoint == "writer" ? writers : readers)[name].insert(r.topic);
      participants.insert(r.participant);
    }
  }
  std::set<std::string> refused_writers;
  for (const auto& [name, topics] : writers) refused_writers.insert(topics.begin(), topics.end());
  EXPECT_EQ(refused_writers, kInjectedTopics);
  // Where each lands: the sim takes the commands, r0 its truth and sequence, the coordinator
  // the fleet's state and statuses; the sim's truth writer and the coordinator's status writer
  // refuse the eavesdropper.
  EXPECT_EQ(writers["sim"].count("r0/cmd_vel"), 1u);
  EXPECT_EQ(writers["sim"].count("sim/agent_hosts"), 1u);
  EXPECT_EQ(writers["sim"].count("sim/host_cmd_vel"), 1u);
  EXPECT_EQ(writers["r0"].count("r0/truth"), 1u);
  EXPECT_EQ(writers["r0"].count("r0/task_sequence"), 1u);
  EXPECT_EQ(writers["coordinator"].count("fleet/state"), 1u);
  EXPECT_EQ(writers["coordinator"].count("mission/task_status"), 1u);
  EXPECT_EQ(readers["sim"].count("sim/truth"), 1u);
  EXPECT_EQ(readers["coordinator"].count("mission/status"), 1u);
  EXPECT_EQ(participants.size(), 2u) << "refusals of endpoints not of the two intruders";
  // The traces (about 10 MB) are kept only to diagnose a failure.
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(out + "/trace");
}

}  // namespace
}  // namespace tcf::test
