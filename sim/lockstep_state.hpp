#pragma once
// What the sim's lockstep knows at the start of a step besides the world (sim/lockstep.cpp),
// for a checkpoint (sim/sim_checkpoint.hpp): a sim killed at any moment of step k resumes
// from the state of the start of k and does step k again, the same (the agents wait for its
// next snapshot and answer k from their latched commands, so nothing moved meanwhile).
#include <string>
#include <vector>

#include "sim/truth_publisher.hpp"

namespace tcf::sim {

struct LockstepState {
  std::vector<RobotReport> reports;           ///< per body
  std::vector<int> done, failed;              ///< sorted task ids
  std::vector<int> newly_done, newly_failed;  ///< found in the answers of the step before
  int plan_id = 0;
  bool replan_due = false;
  bool hold_requested = false;
  long last_hold_request = 0;
  long long last_hold_step = 0;
  std::vector<int> revisions_at_hold;  ///< per body
  int holds = 0;
  std::vector<int> added_task_ids;  ///< released with holds, ascending
  std::vector<int> host_ids;        ///< agent hosts accepted so far
  /// The last line of the log is written: a resumed sim only publishes the final snapshot.
  bool finished = false;
  std::string end_reason;
};

}  // namespace tcf::sim
