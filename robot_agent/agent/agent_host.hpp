#pragma once
// AgentHost: runs the agents of one process - one robot (robot_agent --id N) or many
// (--ids 0-99) - on one DDS participant and one thread. Each agent keeps its own topics,
// state and logic; the host only waits on all their truth readers at once and lets each
// agent answer the steps that reached it, so a process with K agents behaves like K
// processes with one (same commands, same trajectories). A host of several robots also
// says hello on sim/agent_hosts: the sim then sends their truth of a step as one sample
// (h<host>/truth) and the host answers with one (sim/host_cmd_vel), since DDS costs about
// as much per sample as per robot's worth of data (docs/benchmarks/fleet.md).
#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/scenario/scenario.hpp"
#include "robot_agent/agent/agent_journal.hpp"
#include "robot_agent/agent/robot_agent.hpp"

namespace tcf::agent {

/// Robot ids from "3", "0-99", "1,4,7-9" (ascending, no repeats). Throws InputError naming
/// `flag` and the reason for anything else.
std::vector<int> parse_robot_ids(const std::string& text, const std::string& flag);

class AgentHost {
 public:
  /// One agent per id (each id must be in the scenario: InputError otherwise); `config`'s
  /// robot_id is replaced by each id; ids ascend (InputError otherwise). `batch_lockstep`: with
  /// several ids, one truth and one command sample per step for all of them (false: each robot's
  /// own topics).
  /// `journal` (of these robot ids, or null: none): every step answered is journaled there;
  /// the agents first replay the records it read at a resume and carry on from there.
  AgentHost(const dds::Participant& participant, const Scenario& scenario,
            const std::vector<int>& robot_ids, const AgentConfig& config,
            bool batch_lockstep = true, std::unique_ptr<AgentJournal> journal = nullptr);
  ~AgentHost();

  /// Runs until every agent finished or failed: 0 when all finished, 1 when one failed (it
  /// stops and leaves the fleet; the others go on). A stop signal ends it with 0.
  int run();

 private:
  struct Batched;  // the batched lockstep of a host of several robots
  // Writes the hello on sim/agent_hosts and waits (bounded) for the sim to match it.
  void say_hello();
  // Answers the batches that came; notes in `ended` each agent that finished or failed.
  void answer_batches(std::vector<std::pair<std::size_t, AgentStatus>>* ended);
  // A resumed process: every agent replays its journaled steps; the batch of the last step
  // goes out again (after the hello) from `resend_batch`.
  void replay_journal();
  void resend_batch();
  // Logs what the journal cost since `start` (benchmarks read the line).
  void log_journal_cost(std::chrono::steady_clock::time_point start, double start_cpu_s) const;

  const dds::Participant& participant_;
  std::vector<int> robot_ids_;  // ascending, one per agent
  std::vector<std::unique_ptr<RobotAgent>> agents_;
  std::unique_ptr<Batched> batched_;       // null for one robot
  std::unique_ptr<AgentJournal> journal_;  // null: none
};

}  // namespace tcf::agent
