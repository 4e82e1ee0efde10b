#include "sim/host_claims.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace tcf::sim {

HostClaims::HostClaims(std::vector<int> ids) : ids_(std::move(ids)), host_of_(ids_.size(), -1) {}

int HostClaims::index_of(int id) const {
  const auto at = std::find(ids_.begin(), ids_.end(), id);
  return at == ids_.end() ? -1 : static_cast<int>(at - ids_.begin());
}

const AgentHost* HostClaims::find(int host_id) const {
  for (const AgentHost& h : hosts_) {
    if (h.host_id == host_id) return &h;
  }
  return nullptr;
}

HostClaims::Result HostClaims::claim(int host_id, std::span<const int> robot_ids) {
  if (const AgentHost* h = find(host_id)) {
    if (std::equal(h->robot_ids.begin(), h->robot_ids.end(), robot_ids.begin(), robot_ids.end())) {
      return {Outcome::kRepeated, ""};
    }
    return {Outcome::kRefused,
            fmt::format("host {} already has robots {}", host_id, fmt::join(h->robot_ids, ","))};
  }
  AgentHost host{host_id, {}, {}};
  for (const int id : robot_ids) {
    const int index = index_of(id);
    if (index < 0) return {Outcome::kRefused, fmt::format("robot {} is not in the scenario", id)};
    const int other = host_of_[static_cast<std::size_t>(index)];
    if (other >= 0) {
      return {Outcome::kRefused, fmt::format("robot {} is hosted by host {}", id,
                                             hosts_[static_cast<std::size_t>(other)].host_id)};
    }
    host.robot_ids.push_back(id);
    host.indices.push_back(index);
  }
  const int slot = static_cast<int>(hosts_.size());
  for (const int index : host.indices) host_of_[static_cast<std::size_t>(index)] = slot;
  hosts_.push_back(std::move(host));
  return {Outcome::kAccepted, ""};
}

}  // namespace tcf::sim
