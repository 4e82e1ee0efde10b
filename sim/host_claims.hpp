#pragma once
// Which agent host has which robots (pure: no DDS, unit-tested in tests/dds): a hello that
// passed check_host_hello claims its robots unless another host has one of them, or the same
// host claimed other robots before. A host's robots are fixed once accepted: a robot whose
// process ends is lost and stays lost, so a host never needs to give robots back.
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace tcf::sim {

struct AgentHost {
  int host_id = 0;
  std::vector<int> robot_ids;  ///< ascending
  std::vector<int> indices;    ///< the robots' indices in scenario order, same order as ids
};

class HostClaims {
 public:
  /// `ids`: the scenario's robot ids in scenario order.
  explicit HostClaims(std::vector<int> ids);

  enum class Outcome { kAccepted, kRepeated, kRefused };
  struct Result {
    Outcome outcome = Outcome::kRefused;
    std::string reason;  ///< why refused
  };
  /// Claims `robot_ids` (ascending scenario ids, as checked) for `host_id`.
  Result claim(int host_id, std::span<const int> robot_ids);

  /// The host slot of robot index `i`, -1 when it has none.
  int host_of(std::size_t i) const { return host_of_[i]; }
  std::size_t size() const { return hosts_.size(); }
  const AgentHost& host(std::size_t slot) const { return hosts_[slot]; }
  /// The accepted host `host_id`, nullptr when none said hello (or it was refused).
  const AgentHost* find(int host_id) const;
  /// The scenario index of robot `id`, -1 when it has none.
  int index_of(int id) const;

 private:
  std::vector<int> ids_;
  std::vector<AgentHost> hosts_;
  std::vector<int> host_of_;  // per robot index
};

}  // namespace tcf::sim
