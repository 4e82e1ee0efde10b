#pragma once
// Validation of the batched lockstep of an agent process hosting several robots
// (AgentHostHello, HostTruth, HostCommands in idl/sim.idl): pure functions, no DDS call, so
// that libFuzzer drives them (tests/fuzz/fuzz_dds_samples.cpp). They check the envelope, the
// robot ids of the batch; each entry is then checked like a sample of its own robot's topic
// (check_local_truth in the agent, check_command_into in the sim).
#include <optional>
#include <span>
#include <string>

#include "idl/sim.h"

namespace tcf::dds {

/// Why `msg` cannot claim robots (no robot, ids not ascending, the first id is not the host
/// id, a robot not in `scenario_ids`, which is sorted); nullopt when it is valid.
std::optional<std::string> check_host_hello(const tcf_msg_AgentHostHello& msg,
                                            std::span<const int> scenario_ids);

/// Why `msg` cannot be the step of host `host_id` hosting `hosted` (sorted): another host,
/// entries not ascending by robot id (one per robot), a robot the host does not have.
std::optional<std::string> check_host_truth(const tcf_msg_HostTruth& msg, int host_id,
                                            std::span<const int> hosted);

/// Why `msg` cannot be the answers of a host hosting `hosted` (sorted): commands not
/// ascending by robot id, a robot the host does not have.
std::optional<std::string> check_host_commands(const tcf_msg_HostCommands& msg,
                                               std::span<const int> hosted);

/// Where `id` is in `ids` (sorted), searching from `from` on: batches that passed their check
/// list ids ascending, so one pass pairs each entry with its robot. ids.size() when absent.
inline std::size_t position_from(std::span<const int> ids, std::size_t from, long long id) {
  while (from < ids.size() && ids[from] != id) ++from;
  return from;
}

}  // namespace tcf::dds
