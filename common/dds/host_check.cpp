#include "common/dds/host_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "common/dds/sequence.hpp"

namespace tcf::dds {
namespace {
// Why the ids taken by `id_of` from `entries` are not strictly ascending members of `allowed`.
template <class Entries, class IdOf>
std::optional<std::string> check_ids(const Entries& entries, std::span<const int> allowed,
                                     const char* what, IdOf id_of) {
  long long previous = std::numeric_limits<long long>::min();
  for (const auto& entry : entries) {
    const long long id = id_of(entry);
    if (id <= previous) {
      return fmt::format("{} of robot {} after robot {}: ids must ascend, one each", what, id,
                         previous);
    }
    if (!std::binary_search(allowed.begin(), allowed.end(), id)) {
      return fmt::format("{} of robot {}: not one of the host's robots", what, id);
    }
    previous = id;
  }
  return std::nullopt;
}
}  // namespace

std::optional<std::string> check_host_hello(const tcf_msg_AgentHostHello& msg,
                                            std::span<const int> scenario_ids) {
  const auto ids = view(msg.robot_ids);
  if (ids.empty()) return fmt::format("host {} names no robot", msg.host_id);
  if (ids.front() != msg.host_id) {
    return fmt::format("host {}: its first robot is {}, not the host id", msg.host_id, ids.front());
  }
  long long previous = std::numeric_limits<long long>::min();
  for (const int32_t id : ids) {
    if (id <= previous) return fmt::format("host {}: robot ids not ascending", msg.host_id);
    if (!std::binary_search(scenario_ids.begin(), scenario_ids.end(), id)) {
      return fmt::format("host {}: robot {} is not in the scenario", msg.host_id, id);
    }
    previous = id;
  }
  return std::nullopt;
}

std::optional<std::string> check_host_truth(const tcf_msg_HostTruth& msg, int host_id,
                                            std::span<const int> hosted) {
  if (msg.host_id != host_id) return fmt::format("it is for host {}", msg.host_id);
  return check_ids(view(msg.robots), hosted, "truth",
                   [](const tcf_msg_LocalTruth& t) { return t.robot_id; });
}

std::optional<std::string> check_host_commands(const tcf_msg_HostCommands& msg,
                                               std::span<const int> hosted) {
  return check_ids(view(msg.commands), hosted, "command",
                   [](const tcf_msg_VelocityCommand& c) { return c.robot_id; });
}

}  // namespace tcf::dds
