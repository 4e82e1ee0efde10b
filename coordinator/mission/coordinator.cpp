#include "coordinator/mission/coordinator.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>

#include "common/core/error.hpp"
#include "common/dds/log.hpp"
#include "common/dds/shutdown.hpp"
#include "common/dds/waitset.hpp"
#include "coordinator/mission/mission_planner.hpp"
#include "coordinator/mission/mission_report.hpp"
#include "coordinator/mission/mission_tracker.hpp"
#include "coordinator/mission/system_monitor.hpp"

namespace tcf::mission {

using Clock = std::chrono::steady_clock;

namespace {
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string join(const std::vector<int>& ids) {
  std::string out;
  for (const int id : ids) {
    if (!out.empty()) out += ", ";
    out += fmt::format("{}", id);
  }
  return out;
}
}  // namespace

struct Coordinator::Impl {
  Impl(const dds::Participant& participant, const Scenario& scenario,
       const CoordinatorConfig& config)
      : scenario(scenario),
        config(config),
        monitor(participant, scenario),
        planner(participant, scenario, config.allocation, config.plan_id),
        waitset(participant) {
    for (const dds_entity_t c : monitor.conditions()) waitset.attach(c);
  }

  bool wait_for_announces() {
    const auto start = Clock::now();
    for (;;) {
      monitor.poll(nullptr, 0);
      const std::vector<int> missing = monitor.missing_announces();
      if (missing.empty()) return true;
      if (dds::stop_requested() || seconds_since(start) >= config.announce_timeout_s) {
        log::error(
            "robots {} did not announce on fleet/announce within {} s (are their "
            "robot_agent processes running in this DDS domain?)",
            join(missing), config.announce_timeout_s);
        return false;
      }
      waitset.wait(std::chrono::duration<double>(0.2));
    }
  }

  void allocate() {
    Rng rng(config.seed);
    const alloc::AllocationResult& a = planner.allocate(rng);
    log::info(
        "{}: {} of {} tasks allocated, C = {:.2f} m, F = {:.2f}, planned makespan {:.1f} s "
        "({:.2f} s to allocate)",
        alloc::to_string(a.algorithm), a.allocated_tasks, scenario.tasks.size(), a.total_cost,
        a.objective_value, a.makespan_s, a.runtime_s);
    for (const alloc::RobotPlan& plan : a.robots) {
      log::info("  r{}: [{}] u = {:.2f} m", plan.robot_id, join(plan.task_ids), plan.usage);
    }
  }

  // Fails the tasks of newly lost robots (and what needs them) and tells the agents.
  void handle_lost(MissionTracker& tracker) {
    if (!monitor.truth()) return;
    for (const int robot : monitor.truth()->lost) {
      if (!lost.insert(robot).second) continue;
      const std::vector<int> failed = tracker.on_robot_lost(robot);
      log::error("robot {} lost at step {}: tasks [{}] cannot be done", robot,
                 monitor.truth()->step, join(failed));
      for (const int id : failed) planner.publish_failed(id, tracker.find(id)->robot);
    }
  }

  void print_progress(const MissionTracker& tracker, Clock::time_point start) {
    const double wall = seconds_since(start);
    const long long step = monitor.truth() ? monitor.truth()->step : 0;
    std::printf("[coordinator] step %lld (t = %.1f s): %d/%zu tasks done, %zu lost, %.0f steps/s\n",
                step, monitor.truth() ? monitor.truth()->time_s : 0.0, tracker.done_count(),
                scenario.tasks.size(), lost.size(), wall > 0 ? step / wall : 0.0);
    std::fflush(stdout);
  }

  // Follows the mission until the sim's last snapshot or a timeout; returns the reason.
  std::string follow(MissionTracker& tracker, Clock::time_point start) {
    auto last_progress = Clock::now();
    auto last_truth_change = Clock::now();
    long long last_step = -1;
    bool aborted = false;
    int last_done = -1;
    double last_done_time_s = 0.0;
    for (;;) {
      waitset.wait(std::chrono::duration<double>(0.2));
      monitor.poll(&tracker, planner.plan_id());
      handle_lost(tracker);
      const auto& truth = monitor.truth();
      if (truth && truth->step != last_step) {
        last_step = truth->step;
        last_truth_change = Clock::now();
      }
      if (truth && truth->finished) return "sim stopped: " + truth->end_reason;
      if (truth && tracker.done_count() != last_done) {
        last_done = tracker.done_count();
        last_done_time_s = truth->time_s;
      }
      if (!aborted && truth && truth->time_s - last_done_time_s >= config.stall_timeout_s) {
        aborted = true;
        const std::string reason = fmt::format(
            "stalled: no task completed in {} s of simulated time", config.stall_timeout_s);
        log::error("{}", reason);
        planner.publish_status({tcf_msg_MISSION_ABORTED, tracker.done_count(), reason});
      }
      if (!aborted && tracker.resolved() && tracker.failed_count() > 0) {
        aborted = true;
        const std::string reason =
            fmt::format("{} tasks cannot be done (lost robots {})", tracker.failed_count(),
                        join(std::vector<int>(lost.begin(), lost.end())));
        planner.publish_status({tcf_msg_MISSION_ABORTED, tracker.done_count(), reason});
      }
      if (std::chrono::duration<double>(Clock::now() - last_progress).count() >=
          config.progress_period_s) {
        print_progress(tracker, start);
        last_progress = Clock::now();
      }
      if (dds::stop_requested()) return "interrupted by a stop signal";
      if (seconds_since(start) >= config.mission_timeout_s) {
        return fmt::format("mission timeout of {} s", config.mission_timeout_s);
      }
      if (std::chrono::duration<double>(Clock::now() - last_truth_change).count() >=
          config.silence_timeout_s) {
        return fmt::format("no progress from the sim for {} s", config.silence_timeout_s);
      }
    }
  }

  // Statuses travel separately from the sim's snapshot: give the last ones a moment.
  void drain(MissionTracker& tracker) {
    const auto start = Clock::now();
    while (seconds_since(start) < 2.0 && !dds::stop_requested()) {
      monitor.poll(&tracker, planner.plan_id());
      if (seconds_since(start) < 0.3) {  // estimates and statuses still in flight
        waitset.wait(std::chrono::duration<double>(0.05));
        continue;
      }
      bool missing = false;
      for (const TaskRecord& r : tracker.tasks()) {
        if (r.phase == TaskPhase::kDone && (r.finish_step < 0 || r.start_step < 0)) missing = true;
      }
      // An estimate counts the robot's detections of its tag: all must have come in.
      for (const auto& [key, estimate] : monitor.poi_estimates()) {
        const auto it = monitor.detection_counts().find(key);
        const int seen = it == monitor.detection_counts().end() ? 0 : it->second;
        if (seen < estimate.observations) missing = true;
      }
      if (!missing) return;
      waitset.wait(std::chrono::duration<double>(0.05));
    }
  }

  int run() {
    if (!wait_for_announces()) return kExitBadInput;
    allocate();
    MissionTracker tracker(scenario, planner.sequences());
    planner.publish_sequences();
    const auto start = Clock::now();
    log::info("plan {} published; mission running", planner.plan_id());
    const std::string reason = follow(tracker, start);
    const double wall_time_s = seconds_since(start);
    drain(tracker);
    handle_lost(tracker);

    ReportInputs in;
    in.scenario = &scenario;
    in.allocation = &planner.result();
    in.tracker = &tracker;
    in.truth = monitor.truth() ? &*monitor.truth() : nullptr;
    in.robots = &monitor.robots();
    in.lost_robots.assign(lost.begin(), lost.end());
    in.seed = config.seed;
    in.constraints = config.allocation.problem.constraints;
    in.wall_time_s = wall_time_s;
    in.end_reason = reason;
    for (const auto& [key, estimate] : monitor.poi_estimates())
      in.poi_estimates.push_back(estimate);
    in.poi_detections = monitor.poi_detections();
    in.ground_truth_pois =
        config.ground_truth_pois.empty() ? scenario.pois : config.ground_truth_pois;
    const nlohmann::json report = make_report(in);
    std::filesystem::create_directories(config.out_dir);
    const std::string path = (std::filesystem::path(config.out_dir) / "report.json").string();
    write_report(report, path);

    const bool completed = tracker.completed();
    planner.publish_status({completed ? tcf_msg_MISSION_FINISHED : tcf_msg_MISSION_ABORTED,
                            tracker.done_count(), reason});
    print_progress(tracker, start);
    std::printf(
        "[coordinator] %s: %d/%zu tasks done, %lld steps in %.2f s (%.0f steps/s), "
        "report %s\n",
        completed ? "mission completed" : "mission NOT completed", tracker.done_count(),
        scenario.tasks.size(), static_cast<long long>(report["steps"]), wall_time_s,
        static_cast<double>(report["step_rate_hz"]), path.c_str());
    std::fflush(stdout);
    return completed ? kExitCompleted : kExitIncomplete;
  }

  const Scenario& scenario;
  CoordinatorConfig config;
  SystemMonitor monitor;
  MissionPlanner planner;
  dds::WaitSet waitset;
  std::set<int> lost;
};

Coordinator::Coordinator(const dds::Participant& participant, const Scenario& scenario,
                         const CoordinatorConfig& config)
    : impl_(std::make_unique<Impl>(participant, scenario, config)) {}

Coordinator::~Coordinator() = default;

int Coordinator::run() { return impl_->run(); }

}  // namespace tcf::mission
