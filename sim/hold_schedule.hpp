#pragma once
// When the sim holds the lockstep for a re-plan (DESIGN.md, During the mission). A hold at
// step k is a truth snapshot of step k marked `hold` that agents do not answer; the sim
// publishes step k for real only after the coordinator released it on sim/control. Holds
// come at exact steps, so scripted events give the same trajectories every run:
//   - a robot was lost (faults scripted with --fail R@STEP or `events: fail`, or a robot
//     that did not answer step k - 1 in time, or one the coordinator found lost);
//   - a scripted event (`events:` add / cancel) is due at k;
//   - the coordinator asked for one (a run-time request);
//   - POI tasks: a UAV published new estimates and `period_steps` passed since the last hold.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/scenario/scenario.hpp"

namespace tcf::sim {

struct HoldSchedule {
  std::map<long long, std::vector<int>> fail_at;  ///< step -> robot ids to treat as lost
  std::set<long long> events_at;                  ///< steps of scripted add / cancel events
  int poi_period_steps = 0;                       ///< > 0: POI holds at most this often

  /// Robots to fail at step k (empty when none).
  std::vector<int> failures(long long k) const {
    const auto it = fail_at.find(k);
    return it == fail_at.end() ? std::vector<int>{} : it->second;
  }
  /// Any scripted fault or event after step k (the mission may not end before it).
  bool pending_after(long long k) const {
    return (!fail_at.empty() && fail_at.rbegin()->first > k) ||
           (!events_at.empty() && *events_at.rbegin() > k);
  }
  /// A POI hold is due at k: new estimates since the last hold, and the period passed.
  bool poi_due(long long k, long long last_hold_step, bool new_estimates) const {
    return poi_period_steps > 0 && new_estimates && k - last_hold_step >= poi_period_steps;
  }
};

/// The scenario's scripted events and POI rule plus `--fail ROBOT@STEP` flags. Throws
/// InputError naming the flag and the reason (malformed, unknown robot).
HoldSchedule hold_schedule(const Scenario& scenario, const std::vector<std::string>& failures);

}  // namespace tcf::sim
