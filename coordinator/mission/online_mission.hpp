#pragma once
// The mission as it changes while it runs (no DDS): the task set (the scenario's plus those
// added by events, requests and POIs), the book of every task, the lost robots, requests
// waiting for the next hold, and every re-plan. At a hold of step k the coordinator hands
// it the truth of k; it applies what is due (losses, scripted events, queued requests, POI
// tasks), re-allocates the open tasks with the allocation library and returns the new plan.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/core/rng.hpp"
#include "common/perception/poi_estimate.hpp"
#include "common/scenario/scenario.hpp"
#include "coordinator/allocation/problem.hpp"
#include "coordinator/mission/mission_tracker.hpp"
#include "coordinator/mission/mission_views.hpp"
#include "coordinator/mission/task_reach.hpp"

namespace tcf::mission {

/// A request accepted for the next hold, with what was parsed from it.
struct QueuedRequest {
  TaskRequestIn request;
  std::optional<Task> task;  ///< add
  TaskSource source = TaskSource::kRequest;
};

/// What a hold produced.
struct HoldOutcome {
  bool replanned = false;  ///< a new plan was made (else: release under the current one)
  ReplanRecord record;
  std::map<int, std::vector<int>> sequences;  ///< every live robot's new sequence
  std::map<int, double> planned_usage_m;      ///< per live robot
  std::vector<TaskRequestReplyOut> replies;   ///< answers to the requests applied
};

class OnlineMission {
 public:
  OnlineMission(const Scenario& scenario, const std::map<int, std::vector<int>>& first_plan,
                const alloc::ProblemOptions& problem, std::uint64_t seed);
  // reach_ refers to mission_ and problem_: not copied or moved.
  OnlineMission(const OnlineMission&) = delete;
  OnlineMission& operator=(const OnlineMission&) = delete;

  /// Checks a request against the mission now; the reason ("key: reason") if it must be
  /// rejected, else queues it for the next hold. An add is also rejected when no live robot
  /// can ever do it within the mission's limits (task_reach.hpp).
  std::optional<std::string> check_and_queue(const TaskRequestIn& request);
  bool has_queued() const { return !queued_.empty(); }
  /// True when a request with this id waits for the next hold.
  bool is_queued(const std::string& request_id) const;

  /// Applies what is due at the hold of `truth.step` and re-plans when anything changed.
  /// `fused_pois`: the fused estimate of every tag seen (for poi_tasks).
  HoldOutcome on_hold(const TruthView& truth,
                      const std::vector<perception::PoiEstimate>& fused_pois);

  const Scenario& mission() const { return mission_; }
  MissionTracker& tracker() { return tracker_; }
  const MissionTracker& tracker() const { return tracker_; }
  const std::set<int>& lost() const { return lost_; }
  const std::vector<ReplanRecord>& replans() const { return replans_; }
  int plan_id() const { return plan_id_; }
  /// Task ids added since the start, in order.
  const std::vector<int>& added_tasks() const { return added_; }
  /// Every request answered: id -> reply (a repeated id gets the same reply).
  const std::map<std::string, TaskRequestReplyOut>& answered() const { return answered_; }
  void remember_reply(const TaskRequestReplyOut& reply) { answered_[reply.request_id] = reply; }
  /// Step of the last hold answered (-1: none).
  long long last_hold_step() const { return last_hold_step_; }

  /// What the journal holds, for a restarted coordinator (journal.hpp).
  struct Saved {
    int plan_id = 1;
    long long last_hold_step = -1;
    std::set<int> lost;
    std::vector<std::pair<Task, TaskSource>> added;  ///< in order
    std::vector<ReplanRecord> replans;
    std::map<std::string, TaskRequestReplyOut> answered;
    /// The re-plans' generator (std::mt19937_64 as text); empty: as seeded. Without it a
    /// restarted coordinator re-planned from the seed's first draws, and its plans after a
    /// kill differed from the unkilled run's (chaos: 16T-3R-2UGV, coordinator kills).
    std::string rng_state;
  };
  /// The re-plans' generator state as text (Saved::rng_state).
  std::string rng_state() const;
  /// Restores the state after a restart; the tracker is restored separately.
  void restore(const Saved& saved);

 private:
  bool queued_add(int task_id, std::size_t visible) const;
  bool queued_cancel(int task_id, std::size_t visible) const;
  std::optional<std::string> check_add(const Task& task, std::size_t visible) const;
  std::optional<std::string> check_cancel(int task_id, std::size_t visible) const;
  void add_task(const Task& task, TaskSource source, long long step, int source_tag);
  std::vector<std::string> apply_poi_tasks(const std::vector<perception::PoiEstimate>& fused,
                                           long long step, ReplanRecord& record);
  void replan(const TruthView& truth, HoldOutcome& out);

  Scenario mission_;
  MissionTracker tracker_;
  alloc::ProblemOptions problem_;
  TaskReach reach_;                              // after mission_ and problem_, which it reads
  std::map<int, RobotTruthView> fleet_at_hold_;  // the robots at the last hold
  double hold_time_s_ = 0.0;                     // simulated time of the last hold
  Rng rng_;
  std::set<int> lost_;
  std::vector<QueuedRequest> queued_;
  std::vector<ReplanRecord> replans_;
  std::vector<int> added_;
  std::map<std::string, TaskRequestReplyOut> answered_;
  int plan_id_ = 1;
  long long last_hold_step_ = -1;
};

}  // namespace tcf::mission
