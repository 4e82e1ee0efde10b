#include "sim/agent_hosts.hpp"

#include <algorithm>

#include "common/dds/host_check.hpp"
#include "common/dds/log.hpp"
#include "common/dds/matched.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/topic_names.hpp"

namespace tcf::sim {
namespace {
std::vector<int> ids_of(const Scenario& scenario) {
  std::vector<int> ids;
  for (const Robot& robot : scenario.robots) ids.push_back(robot.id);
  return ids;
}
// Steps a hello may wait for its robots' command writers before the sim says so (once).
constexpr int kPatientTries = 100;
}  // namespace

AgentHosts::AgentHosts(const dds::Participant& participant, const Scenario& scenario,
                       std::vector<dds_entity_t> command_readers)
    : sorted_ids_(ids_of(scenario)),
      command_readers_(std::move(command_readers)),
      claims_(ids_of(scenario)),
      topic_(participant, topics::kAgentHosts),
      reader_(participant, topic_, dds::qos::latched()) {
  std::sort(sorted_ids_.begin(), sorted_ids_.end());
}

void AgentHosts::take_hellos() {
  reader_.take_each([&](const tcf_msg_AgentHostHello& msg, const dds_sample_info_t& info) {
    if (auto reason = dds::check_host_hello(msg, sorted_ids_)) {
      log::error("rejected {}: {}", reader_.topic_name(), *reason);
      return;
    }
    const auto participant = dds::writer_participant(reader_.get(), info.publication_handle);
    if (!participant) return;  // its writer is gone already
    const auto ids = dds::view(msg.robot_ids);
    Waiting hello{msg.host_id, std::vector<int>(ids.begin(), ids.end()), *participant, 0};
    // One waiting hello per host id (a scenario robot's): the newest replaces an older one,
    // so hellos cannot pile up.
    const auto same = std::find_if(waiting_.begin(), waiting_.end(),
                                   [&](const Waiting& w) { return w.host_id == msg.host_id; });
    if (same != waiting_.end()) {
      *same = std::move(hello);
    } else {
      waiting_.push_back(std::move(hello));
    }
  });
}

bool AgentHosts::from_the_agents_process(const Waiting& hello,
                                         const std::vector<char>& lost) const {
  return std::all_of(hello.robot_ids.begin(), hello.robot_ids.end(), [&](int id) {
    const auto index = static_cast<std::size_t>(claims_.index_of(id));
    if (index < lost.size() && lost[index]) return true;
    return dds::has_writer_of(command_readers_[index], hello.participant);
  });
}

std::vector<AgentHost> AgentHosts::poll(const std::vector<char>& lost) {
  take_hellos();
  std::vector<AgentHost> accepted;
  for (auto it = waiting_.begin(); it != waiting_.end();) {
    if (!from_the_agents_process(*it, lost)) {
      if (++it->tries == kPatientTries) {
        log::warn(
            "{} of host {}: not every robot's r<i>/cmd_vel writer is in its process yet; its "
            "robots keep their own topics until they are",
            reader_.topic_name(), it->host_id);
      }
      ++it;
      continue;
    }
    const HostClaims::Result result = claims_.claim(it->host_id, it->robot_ids);
    if (result.outcome == HostClaims::Outcome::kRefused) {
      log::error("rejected {} of host {}: {}", reader_.topic_name(), it->host_id, result.reason);
    } else if (result.outcome == HostClaims::Outcome::kAccepted) {
      const AgentHost& host = claims_.host(claims_.size() - 1);
      log::info("agent host {}: {} robots in one process, one sample per step each way",
                host.host_id, host.robot_ids.size());
      accepted.push_back(host);
    }
    it = waiting_.erase(it);
  }
  return accepted;
}

}  // namespace tcf::sim
