#pragma once
// The agent processes that host several robots (sim/agent_hosts, idl/sim.idl): the sim
// writes their robots' truth as one HostTruth and takes their answers as one HostCommands
// per step. A hello is accepted when it passes its check (common/dds/host_check.hpp), its
// claim is free (HostClaims), and it comes from the process that writes each claimed robot's
// own r<i>/cmd_vel, so that no other participant can take a robot's lockstep away from its
// agent. Until then (discovery of those writers may lag the hello) it waits; robots without
// a host keep their own r<i>/ topics.
#include <dds/dds.h>

#include <vector>

#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "common/scenario/scenario.hpp"
#include "sim/host_claims.hpp"

namespace tcf::sim {

class AgentHosts {
 public:
  /// `command_readers`: the sim's r<i>/cmd_vel reader of each robot, in scenario order.
  AgentHosts(const dds::Participant& participant, const Scenario& scenario,
             std::vector<dds_entity_t> command_readers);

  /// Takes the hellos received, tries those still waiting; returns the hosts accepted now.
  /// `lost` (per robot index, scenario order; may be empty): a lost robot's agent may have
  /// left its process, so its writer is not asked for (a sim resumed after a loss).
  std::vector<AgentHost> poll(const std::vector<char>& lost = {});

  /// The hosts accepted so far and their robots.
  const HostClaims& claims() const { return claims_; }

 private:
  struct Waiting {
    int host_id = 0;
    std::vector<int> robot_ids;
    dds_guid_t participant{};  // of the hello's writer
    int tries = 0;
  };
  void take_hellos();
  bool from_the_agents_process(const Waiting& hello, const std::vector<char>& lost) const;

  std::vector<int> sorted_ids_;  // the scenario's robot ids, ascending
  std::vector<dds_entity_t> command_readers_;
  HostClaims claims_;
  dds::Topic<tcf_msg_AgentHostHello> topic_;
  dds::Reader<tcf_msg_AgentHostHello> reader_;
  std::vector<Waiting> waiting_;
};

}  // namespace tcf::sim
