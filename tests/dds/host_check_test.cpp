// common/dds/host_check: the envelopes of the batched lockstep, hand cases per rejection.
#include "common/dds/host_check.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "common/dds/sequence.hpp"

namespace tcf::dds {
namespace {

const std::vector<int> kScenario{0, 1, 2, 5, 9};
const std::vector<int> kHosted{1, 2, 5};

std::string reason_of(const std::optional<std::string>& r) { return r.value_or("accepted"); }

std::string hello(std::vector<int32_t> ids, int host_id) {
  tcf_msg_AgentHostHello msg{};
  msg.host_id = host_id;
  borrow(msg.robot_ids, ids);
  return reason_of(check_host_hello(msg, kScenario));
}

TEST(HostCheck, HelloNamesAscendingScenarioRobotsFromItsHostId) {
  EXPECT_EQ(hello({1, 2, 5}, 1), "accepted");
  EXPECT_EQ(hello({9}, 9), "accepted");
  EXPECT_EQ(hello({}, 1), "host 1 names no robot");
  EXPECT_EQ(hello({2, 5}, 1), "host 1: its first robot is 2, not the host id");
  EXPECT_EQ(hello({1, 5, 2}, 1), "host 1: robot ids not ascending");
  EXPECT_EQ(hello({1, 1}, 1), "host 1: robot ids not ascending");
  EXPECT_EQ(hello({1, 3}, 1), "host 1: robot 3 is not in the scenario");
}

std::string truth(std::vector<int> ids, int host_id) {
  std::vector<tcf_msg_LocalTruth> entries(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) entries[i].robot_id = ids[i];
  tcf_msg_HostTruth msg{};
  msg.host_id = host_id;
  borrow(msg.robots, entries);
  return reason_of(check_host_truth(msg, 1, kHosted));
}

TEST(HostCheck, TruthIsForThisHostAndItsRobotsInOrder) {
  EXPECT_EQ(truth({1, 2, 5}, 1), "accepted");
  EXPECT_EQ(truth({5}, 1), "accepted");  // the others lost or ended: a subset is fine
  EXPECT_EQ(truth({1}, 0), "it is for host 0");
  EXPECT_EQ(truth({2, 1}, 1), "truth of robot 1 after robot 2: ids must ascend, one each");
  EXPECT_EQ(truth({2, 2}, 1), "truth of robot 2 after robot 2: ids must ascend, one each");
  EXPECT_EQ(truth({1, 9}, 1), "truth of robot 9: not one of the host's robots");
}

std::string commands(std::vector<int> ids) {
  std::vector<tcf_msg_VelocityCommand> entries(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) entries[i].robot_id = ids[i];
  tcf_msg_HostCommands msg{};
  msg.host_id = 1;
  borrow(msg.commands, entries);
  return reason_of(check_host_commands(msg, kHosted));
}

TEST(HostCheck, CommandsAreTheHostsRobotsInOrder) {
  EXPECT_EQ(commands({1, 2, 5}), "accepted");
  EXPECT_EQ(commands({}), "accepted");
  EXPECT_EQ(commands({5, 2}), "command of robot 2 after robot 5: ids must ascend, one each");
  EXPECT_EQ(commands({0}), "command of robot 0: not one of the host's robots");
  EXPECT_EQ(commands({-1}), "command of robot -1: not one of the host's robots");
}

}  // namespace
}  // namespace tcf::dds
