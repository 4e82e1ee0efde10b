#pragma once
// The agent processes that host several robots (sim/agent_hosts, idl/sim.idl): which robots
// each claims, so that the sim writes their truth as one HostTruth and takes their answers
// as one HostCommands per step. A hello that fails its check (common/dds/host_check.hpp) or
// claims a robot another host has is rejected with a logged error; those robots stay on
// their own r<i>/ topics.
#include <vector>

#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "common/scenario/scenario.hpp"

namespace tcf::sim {

struct AgentHost {
  int host_id = 0;
  std::vector<int> robot_ids;  ///< ascending
  std::vector<int> indices;    ///< the robots' indices in scenario order, same order
};

class AgentHosts {
 public:
  AgentHosts(const dds::Participant& participant, const Scenario& scenario);

  /// Takes the hellos received; returns the hosts accepted now (in arrival order).
  std::vector<AgentHost> poll();

  /// The host slot (index into the hosts accepted so far) of robot index `i`, -1 when the
  /// robot has none.
  int host_of(std::size_t i) const { return host_of_[i]; }
  std::size_t size() const { return hosts_.size(); }

 private:
  std::vector<int> sorted_ids_;  // the scenario's robot ids, ascending
  std::vector<int> ids_;         // in scenario order
  dds::Topic<tcf_msg_AgentHostHello> topic_;
  dds::Reader<tcf_msg_AgentHostHello> reader_;
  std::vector<AgentHost> hosts_;
  std::vector<int> host_of_;  // per robot index
};

}  // namespace tcf::sim
