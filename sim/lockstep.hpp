#pragma once
// The sim's lockstep loop (DESIGN.md, Lockstep time):
//   1. publish truth for step k (and the camera frames due at k, via the hook);
//   2. wait for a command stamped k from every live robot, at most step_timeout_s of wall
//      clock; a robot that does not answer is reported lost and held still from then on;
//   3. log step k, integrate over dt, k <- k + 1.
// Between 1 and 2 the sim may hold for a re-plan (sim/hold_schedule.hpp). It starts when
// the coordinator's mission/status says RUNNING and stops when every live robot reports its
// sequence complete (with no re-plan or scripted event pending), the coordinator ends the
// mission, every robot is lost, max_steps is reached or a stop signal arrives.
#include <functional>
#include <string>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/scenario/scenario.hpp"
#include "sim/hold_schedule.hpp"
#include "sim/lockstep_state.hpp"
#include "sim/world/trajectory_log.hpp"
#include "sim/world/world.hpp"

namespace tcf::sim {

struct LockstepParams {
  double step_timeout_s = 5.0;    ///< wall-clock time a robot has to answer a step, > 0
  double start_timeout_s = 60.0;  ///< wait for the mission to start and the first answers, > 0
  long long max_steps = 200000;   ///< hard bound on the number of steps, > 0
  /// Wall-clock time a hold waits for the coordinator's answer (it may be restarting), > 0;
  /// then the robots go on with the plan they have.
  double hold_timeout_s = 120.0;
  HoldSchedule holds;  ///< scripted faults and events, POI holds
  /// At most this many steps per wall-clock second (0: as fast as the robots answer), so an
  /// operator can watch and send requests; pacing never changes what happens at a step.
  double max_rate_hz = 0.0;
  /// When set, the first step waits (at most start_gate_timeout_s, then goes on) until this
  /// file exists: the recording dashboard writes it once it has matched the fleet's writers.
  std::string start_gate_file;
  double start_gate_timeout_s = 30.0;  ///< > 0
};

/// How a run ended.
struct LockstepResult {
  long long steps = 0;  ///< steps integrated
  std::string end_reason;
  std::vector<int> lost_robots;
  double wall_time_s = 0.0;  ///< from the first snapshot to the last
  int holds = 0;             ///< re-plan holds answered
};

/// Thrown when no mission starts within start_timeout_s.
class StartTimeout : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Checkpoints (sim/sim_checkpoint.hpp): the lockstep hands its state to `save` at every
/// step once its hold is decided (and held), before the step's snapshot, and once more
/// after the log's last line; `resume` is the state a
/// killed sim saved last (with the world already restored), from which run() goes on.
struct Checkpointing {
  std::function<void(const LockstepState&)> save;  ///< empty: no checkpoints
  const LockstepState* resume = nullptr;           ///< null: a fresh run
};

class Lockstep {
 public:
  /// Called before the truth of each step is published (camera frames); returns, per
  /// body, whether a camera frame stamped with the step was published for it.
  using StepHook = std::function<std::vector<bool>(const World& world)>;

  Lockstep(const dds::Participant& participant, const Scenario& scenario, World& world,
           TrajectoryLog& log, const LockstepParams& params, StepHook before_truth = {},
           Checkpointing checkpointing = {});
  ~Lockstep();

  /// Runs the whole mission. Throws StartTimeout when the mission never starts.
  LockstepResult run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tcf::sim
