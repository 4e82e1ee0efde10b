#pragma once
// The coordinator process's recipe (thesis Table 5.1: command interface, system monitor,
// mission planner): wait for every robot of the scenario to announce, allocate, publish
// the sequences, follow the mission until the sim's last snapshot, write report.json.
#include <cstdint>
#include <string>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/scenario/scenario.hpp"
#include "coordinator/allocation/allocator.hpp"

namespace tcf::mission {

struct CoordinatorConfig {
  std::string out_dir = ".";  ///< report.json goes here
  /// Ground-truth POIs the fused estimates are evaluated against (default: the scenario's).
  std::vector<Poi> ground_truth_pois;
  alloc::AllocatorOptions allocation;  ///< algorithm, objective, search parameters
  std::uint64_t seed = 1;              ///< seed of the allocation's generator
  int plan_id = 1;                     ///< id of the plan published, > 0
  double announce_timeout_s = 60.0;    ///< wait for the announces, > 0
  double mission_timeout_s = 3600.0;   ///< end the mission after this much wall time, > 0
  /// End when the sim sends nothing for this long, > 0. Longer than the sim's own waits
  /// (60 s for the first answers, 5 s per step), so that a robot that never answers is
  /// reported lost by the sim before the coordinator gives up on the sim.
  double silence_timeout_s = 90.0;
  /// Abort when no task is completed for this much simulated time (robots stuck), s, > 0.
  double stall_timeout_s = 600.0;
  double progress_period_s = 1.0;  ///< progress line period on stdout, > 0
  /// A robot whose fleet/state liveliness ended is reported lost only once it has stayed
  /// silent this long, s, >= 0 (0: at once). The launcher gives the sim's step timeout when it
  /// restarts dead agents: one that comes back in time keeps its robot, and one that does
  /// not loses it to the sim's step timeout, as before.
  double liveliness_grace_s = 0.0;
  /// Take over a running mission from <out_dir>/coordinator_journal.json and DDS instead
  /// of allocating (the launcher restarts a coordinator that died with this).
  bool resume = false;
};

/// Exit codes of run().
inline constexpr int kExitCompleted = 0;   ///< every task done
inline constexpr int kExitIncomplete = 1;  ///< the mission ended with tasks not done

class Coordinator {
 public:
  Coordinator(const dds::Participant& participant, const Scenario& scenario,
              const CoordinatorConfig& config);
  ~Coordinator();

  /// Runs the mission; returns kExitCompleted, kExitIncomplete, or tcf::kExitBadInput when
  /// robots did not announce in time.
  int run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tcf::mission
