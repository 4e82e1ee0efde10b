#include "sim/agent_hosts.hpp"

#include <algorithm>

#include "common/dds/host_check.hpp"
#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/topic_names.hpp"

namespace tcf::sim {

AgentHosts::AgentHosts(const dds::Participant& participant, const Scenario& scenario)
    : topic_(participant, topics::kAgentHosts),
      reader_(participant, topic_, dds::qos::latched()),
      host_of_(scenario.robots.size(), -1) {
  for (const Robot& robot : scenario.robots) ids_.push_back(robot.id);
  sorted_ids_ = ids_;
  std::sort(sorted_ids_.begin(), sorted_ids_.end());
}

std::vector<AgentHost> AgentHosts::poll() {
  std::vector<AgentHost> accepted;
  reader_.take_each([&](const tcf_msg_AgentHostHello& msg) {
    if (auto reason = dds::check_host_hello(msg, sorted_ids_)) {
      log::error("rejected {}: {}", reader_.topic_name(), *reason);
      return;
    }
    AgentHost host;
    host.host_id = msg.host_id;
    for (const int32_t id : dds::view(msg.robot_ids)) {
      const auto at = std::find(ids_.begin(), ids_.end(), id);
      const auto index = static_cast<std::size_t>(at - ids_.begin());
      if (host_of_[index] >= 0) {
        // A repeated hello of the same host is not news; another host's claim is refused.
        if (hosts_[static_cast<std::size_t>(host_of_[index])].host_id != msg.host_id) {
          log::error("rejected {} of host {}: robot {} is hosted by host {}", reader_.topic_name(),
                     msg.host_id, id, hosts_[static_cast<std::size_t>(host_of_[index])].host_id);
        }
        return;
      }
      host.robot_ids.push_back(id);
      host.indices.push_back(static_cast<int>(index));
    }
    const int slot = static_cast<int>(hosts_.size());
    for (const int index : host.indices) host_of_[static_cast<std::size_t>(index)] = slot;
    log::info("agent host {}: {} robots in one process, one sample per step each way", host.host_id,
              host.robot_ids.size());
    hosts_.push_back(host);
    accepted.push_back(std::move(host));
  });
  return accepted;
}

}  // namespace tcf::sim
