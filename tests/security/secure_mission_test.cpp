// DDS Security: the fleet with the identities of scripts/make-certs.sh flies the same mission
// bit for bit, shows no topic name and no payload to a capture, and accepts no sample from a
// participant without an identity, with an identity but no permission, with its own checks
// off, or with permissions it signed itself (and, in secure_remote_checks_test, with its own
// middleware's checks skipped).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <thread>

#include "tests/dds_domains.hpp"
#include "tests/hosts/hosts_harness.hpp"
#include "tests/security/secure_harness.hpp"

namespace tcf::test {
namespace {

using namespace std::chrono_literals;

const char* const kDumpcap = "/usr/bin/dumpcap";

// Every UDP datagram of one DDS domain on lo while a mission runs (Cyclone's ports of
// domain d: 7400 + 250 d onwards); the capture's bytes.
std::string captured_mission(const std::string& out, int domain,
                             const std::vector<std::string>& extra, int* code) {
  const int low = 7400 + 250 * domain;
  const std::string pcap = out + ".pcapng";
  std::filesystem::remove(pcap);
  ProcessGroup capture;
  const pid_t dumpcap = capture.start(
      {kDumpcap, "-q", "-i", "lo", "-f",
       "udp portrange " + std::to_string(low) + "-" + std::to_string(low + 249), "-w", pcap},
      out + ".dumpcap.log");
  const auto deadline = std::chrono::steady_clock::now() + 15s;
  while ((!std::filesystem::exists(pcap) || std::filesystem::file_size(pcap) == 0) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(50ms);
  }
  EXPECT_TRUE(std::filesystem::exists(pcap)) << read_text(out + ".dumpcap.log");
  std::this_thread::sleep_for(300ms);  // the header is written just before capturing starts
  *code = run_launcher(scenario_path("6T-2R"), out, domain, extra, 60);
  capture.signal(dumpcap, SIGTERM);  // dumpcap writes what it holds and exits
  capture.wait(dumpcap, 10s);
  return read_text(pcap);
}

// What must not be readable on the wire: topic and type names, the robots' type strings
// carried in every announcement and truth snapshot.
const std::vector<std::string> kSecrets = {"sim/truth",  "r0/task_sequence", "fleet/state",
                                           "r1/cmd_vel", "TruthSnapshot",    "epsilon"};

TEST(Secure, MissionIsUnchangedAndACaptureShowsNoTopicOrPayload) {
  if (::access(kDumpcap, X_OK) != 0)
    GTEST_SKIP() << kDumpcap << " missing (scripts/setup.sh: tshark)";
  const std::string certs = make_certs("security_capture");
  int code = -1;
  const std::string plain_out = fresh_dir("security_capture_plain");
  const std::string plain = captured_mission(plain_out, domain::kSecurePlainCapture, {}, &code);
  ASSERT_EQ(code, 0) << read_text(plain_out + ".launch.log");
  const std::string secure_out = fresh_dir("security_capture_secure");
  const std::string secure =
      captured_mission(secure_out, domain::kSecureCapture, {"--secure", certs}, &code);
  ASSERT_EQ(code, 0) << read_text(secure_out + ".launch.log");

  // The capture works: the plain mission's names and payload are there to be read.
  ASSERT_GT(secure.size(), 100000u) << "the secure capture holds the mission's traffic";
  for (const std::string& secret : kSecrets) {
    EXPECT_NE(plain.find(secret), std::string::npos) << secret << " not in the plain capture";
    EXPECT_EQ(secure.find(secret), std::string::npos)
        << secret << " readable in the secure capture";
  }
  EXPECT_TRUE(read_text(plain_out + "/trajectory.jsonl") ==
              read_text(secure_out + "/trajectory.jsonl"))
      << "the secure mission differs from the plain one";
}

TEST(Secure, WritersWithoutIdentityOrPermissionChangeNothing) {
  const std::string certs = make_certs("security_intruders", {"intruder"});
  const std::string forged = forge_intruder(certs, "security_forged");
  ASSERT_FALSE(::testing::Test::HasFailure());
  const std::string plain_out = fresh_dir("security_reference");
  ASSERT_EQ(run_launcher(scenario_path("6T-2R"), plain_out, domain::kSecureIntrudersPlain), 0);

  // Four writers of malformed truth, sequences, commands, statuses ... on the fleet's domain.
  const std::string out = fresh_dir("security_injected");
  ProcessGroup intruders;
  const std::map<std::string, std::string> configs = {
      {"none", source_dir() + "/configs/dds/loopback.xml"},  // no identity at all
      {"granted_nothing", ""},                               // the fleet's CA, no permission
      {"checks_off", forged + "/lenient.xml"},
      {"self_signed_permissions", forged + "/forged.xml"}};
  for (const auto& [name, config] : configs) {
    const std::vector<std::string> env = {
        config.empty() ? secure_env(certs, "intruder", out + "/granted_nothing.xml")
                       : "CYCLONEDDS_URI=file://" + config};
    intruders.start({TCF_INJECT_BIN, "--domain", std::to_string(domain::kSecureIntruders),
                     "--robot", "0", "--linger-s", "60"},
                    out + "/inject_" + name + ".log", env);
  }
  std::this_thread::sleep_for(1s);  // their latched samples are waiting for readers
  ASSERT_EQ(
      run_launcher(scenario_path("6T-2R"), out, domain::kSecureIntruders, {"--secure", certs}, 60),
      0)
      << read_text(out + ".launch.log");
  intruders.kill_all();

  // No process saw a sample of theirs: a plain fleet logs a rejection for each (fault_test).
  expect_injections_changed_nothing(plain_out, out);
  // Why each was refused, by its own middleware or by the fleet's.
  EXPECT_NE(read_text(out + "/inject_granted_nothing.log").find("Not Allowed By Security"),
            std::string::npos);
  EXPECT_NE(read_text(out + "/inject_checks_off.log").find("security_attributes mismatch"),
            std::string::npos);
  std::string fleet_logs;
  for (const std::string label : {"sim", "coordinator", "r0", "r1"})
    fleet_logs += read_text(out + "/logs/" + label + ".log");
  EXPECT_NE(fleet_logs.find("Could not get remote participant"), std::string::npos)
      << "the self-signed permissions were not refused by the fleet";
}

// The secure fleet on the LAN profile: each process on its own emulated host, 10 % loss.
TEST(Secure, SecureFleetOnLossyEmulatedHosts) {
  TCF_SKIP_WITHOUT_NETNS();
  const std::string certs = make_certs("security_hosts_certs");
  const std::string plain_out = fresh_dir("security_hosts_reference");
  ASSERT_EQ(run_launcher(scenario_path("6T-2R"), plain_out, domain::kSecureLossyHostsPlain), 0);
  const std::string out = fresh_dir("security_hosts");
  ASSERT_EQ(run_launcher(scenario_path("6T-2R"), out, domain::kSecureLossyHosts,
                         {"--hosts", "--loss", "10", "--secure", certs}, 60),
            0)
      << read_text(out + ".launch.log");
  EXPECT_NE(read_text(out + "/dds/r0.xml").find(certs + "/r0/permissions.p7s"), std::string::npos);
  EXPECT_TRUE(read_text(plain_out + "/trajectory.jsonl") == read_text(out + "/trajectory.jsonl"))
      << "the secure mission over lossy hosts differs from the plain loopback one";
  reap_stale_namespaces();
}

}  // namespace
}  // namespace tcf::test
