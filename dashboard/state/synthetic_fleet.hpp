#pragma once
// A seeded synthetic mission of many robots, as the messages the dashboard is fed (for
// the dashboard at 1000 robots, tested and benchmarked without running 1000 agents). Each
// robot drives in straight lines at its speed to its tasks (each near the previous one),
// performs each for a few steps, and reports task status on every change; a few robots are
// lost part-way. The generator also counts what a correct dashboard must show at the end.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "dashboard/state/messages.hpp"

namespace tcf::dash {

struct SyntheticFleetOptions {
  int robots = 1000;
  int tasks_per_robot = 4;
  int steps = 100;              ///< truth snapshots, one per step
  double dt_s = 0.1;            ///< step length
  double lost_fraction = 0.01;  ///< robots lost at steps / 2 (rounded down)
  std::uint32_t seed = 1;
};

/// What the dashboard must show after the last message.
struct SyntheticFleetExpect {
  int tasks_total = 0;
  int tasks_done = 0;
  std::map<std::string, int> robots_by_status;  ///< "busy", "idle", "done", "lost"
  std::map<std::string, int> robots_by_type;
  std::vector<int> lost;   ///< ids of the lost robots, ascending
  int truth_messages = 0;  ///< one per step
};

struct SyntheticFleet {
  std::vector<RecordedMessage> messages;  ///< in order, time_s = step x dt
  SyntheticFleetExpect expect;
};

/// The mission status (running), announces, plan-1 sequences, then per step the task
/// statuses that changed and one truth snapshot of every robot, then the finished status.
SyntheticFleet make_synthetic_fleet(const SyntheticFleetOptions& options = {});

}  // namespace tcf::dash
