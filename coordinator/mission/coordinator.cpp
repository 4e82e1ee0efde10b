#include "coordinator/mission/coordinator.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "common/core/clock.hpp"
#include "common/core/error.hpp"
#include "common/dds/log.hpp"
#include "common/dds/shutdown.hpp"
#include "common/dds/waitset.hpp"
#include "coordinator/mission/journal.hpp"
#include "coordinator/mission/mission_planner.hpp"
#include "coordinator/mission/mission_report.hpp"
#include "coordinator/mission/mission_tracker.hpp"
#include "coordinator/mission/online_channels.hpp"
#include "coordinator/mission/online_mission.hpp"
#include "coordinator/mission/progress_watch.hpp"
#include "coordinator/mission/system_monitor.hpp"

namespace tcf::mission {

using Clock = std::chrono::steady_clock;

namespace {
// A queued request whose hold has not come within this many sim steps is asked for again:
// the sim keeps only the newest sim/control sample, so a release it had not read yet can
// overtake the request. It holds at the first step after it read one, so a few steps
// without a hold mean the request was overtaken; asking twice costs at most an empty hold.
constexpr long long kHoldRequestRetrySteps = 5;
// At a hold, wait at most this long for the POI estimates the truth says the agents wrote.
// They were written before the step was answered and normally arrive within milliseconds;
// 10 s covers a loaded machine, after which the hold goes on without the missing ones.
constexpr double kEstimatesTimeoutS = 10.0;
// At the end, statuses and detections travel apart from the sim's last snapshot: they get
// at least kDrainSettleS to come in and at most kDrainTimeoutS, so one that never comes
// (its writer died) does not keep the report from being written.
constexpr double kDrainSettleS = 0.3;
constexpr double kDrainTimeoutS = 2.0;

}  // namespace

struct Coordinator::Impl {
  Impl(const dds::Participant& participant, const Scenario& scenario,
       const CoordinatorConfig& config)
      : config(config),
        online(scenario, {}, config.allocation.problem, config.seed),
        monitor(participant, online.mission()),
        planner(participant, online.mission(), config.allocation, config.plan_id),
        channels(participant),
        waitset(participant) {
    for (const dds_entity_t c : monitor.conditions()) waitset.attach(c);
    waitset.attach(channels.requests_available());
  }

  const Scenario& mission() const { return online.mission(); }

  bool wait_for_announces() {
    const auto start = Clock::now();
    for (;;) {
      monitor.poll(nullptr);
      const std::vector<int> missing = monitor.missing_announces();
      if (missing.empty()) {
        announce_wall_s = seconds_since(start);
        log::info("all {} robots announced {:.2f} s after the coordinator started",
                  mission().robots.size(), announce_wall_s);
        return true;
      }
      if (dds::stop_requested() || seconds_since(start) >= config.announce_timeout_s) {
        log::error(
            "robots {} did not announce on fleet/announce within {} s (are their "
            "robot_agent processes running in this DDS domain?)",
            fmt::join(missing, ", "), config.announce_timeout_s);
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
        alloc::to_string(a.algorithm), a.allocated_tasks, mission().tasks.size(), a.total_cost,
        a.objective_value, a.makespan_s, a.runtime_s);
    for (const alloc::RobotPlan& plan : a.robots) {
      log::info("  r{}: [{}] u = {:.2f} m", plan.robot_id, fmt::join(plan.task_ids, ", "),
                plan.usage);
    }
    online.tracker().set_plan(planner.plan_id(), planner.sequences());
  }

  // Run-time requests: checked at once; a bad one is answered now and changes nothing, a
  // good one waits for the hold the sim makes at its next step.
  // A burst costs one hold request, whatever its size, and a journal write only when it
  // rejected one (the rejection is journaled before it is sent, so a restarted coordinator
  // gives a repeated id the same answer). Queued requests are not journaled: a restarted
  // coordinator takes them again from the latched topic, and the hold counter is journaled
  // at the hold; if the journal's counter is older, the sim sees it change and holds once
  // more for nothing.
  void take_requests() {
    std::vector<TaskRequestReplyOut> replies;
    bool queued = false;
    bool rejected = false;
    for (const TaskRequestIn& request : channels.take_requests()) {
      if (const auto it = online.answered().find(request.request_id);
          it != online.answered().end()) {
        replies.push_back(it->second);  // a repeated request gets the same answer
        continue;
      }
      // Sent again before its hold: the reply, keyed by the id, answers both.
      if (online.is_queued(request.request_id)) continue;
      if (auto reason = online.check_and_queue(request)) {
        const TaskRequestReplyOut reply{
            request.request_id, false, request.task_id, 0, -1, -1, *reason};
        online.remember_reply(reply);
        replies.push_back(reply);
        rejected = true;
        continue;
      }
      queued = true;
    }
    if (queued) {
      channels.request_hold(planner.plan_id());
      hold_requested_at = monitor.truth() ? monitor.truth()->step : 0;
    }
    if (rejected) save_journal();
    for (const TaskRequestReplyOut& reply : replies) channels.reply(reply);
    // A request sample can be overtaken by a release the sim had not read yet (it keeps the
    // newest control sample only): ask again when no hold came within a few steps.
    const auto& truth = monitor.truth();
    if (online.has_queued() && truth && !truth->hold &&
        truth->step > hold_requested_at + kHoldRequestRetrySteps) {
      channels.request_hold(planner.plan_id());
      hold_requested_at = truth->step;
    }
  }

  // The agents publish an estimate before they answer the step it was made at, and the
  // truth of step k carries how many each agent had written: wait until they are all here,
  // so a hold sees exactly the estimates of steps < k (lockstep-exact POI tasks).
  void wait_for_estimates(const TruthView& truth) {
    const auto start = Clock::now();
    for (;;) {
      std::vector<int> missing;
      for (const auto& [id, robot] : truth.robots) {
        const auto it = monitor.poi_revisions().find(id);
        if (robot.poi_revision > (it == monitor.poi_revisions().end() ? 0 : it->second) &&
            !estimates_given_up.contains(id)) {
          missing.push_back(id);
        }
      }
      if (missing.empty()) return;
      if (seconds_since(start) > kEstimatesTimeoutS || dds::stop_requested()) {
        log::error(
            "step {}: POI estimates of robots {} still missing after {} s; going on "
            "without them",
            truth.step, fmt::join(missing, ", "), kEstimatesTimeoutS);
        // A lost robot's agent has stopped: what did not come will not (its samples are
        // kept in coordinator_lost_pois.json once seen, so this is a journal that lost them).
        for (const int id : missing) {
          if (online.lost().contains(id)) estimates_given_up.insert(id);
        }
        return;
      }
      waitset.wait(std::chrono::duration<double>(0.05));
      monitor.poll(&online.tracker());
    }
  }

  void answer_hold(const TruthView& truth) {
    // Requests delivered while the sim came to this hold are answered by it too: one re-plan
    // for all of them, instead of a hold of their own at the next step.
    take_requests();
    std::vector<perception::PoiEstimate> fused;
    if (mission().poi_tasks) {
      wait_for_estimates(truth);
      std::vector<perception::PoiEstimate> all;
      for (const auto& [key, estimate] : monitor.poi_estimates()) all.push_back(estimate);
      fused = perception::fuse_estimates(all);
    }
    const HoldOutcome outcome = online.on_hold(truth, fused);
    if (outcome.replanned) {
      planner.publish_plan(online.plan_id(), outcome.sequences, outcome.planned_usage_m,
                           truth.step);
      for (const int id : outcome.record.cancelled) {
        planner.publish_task_state(id, online.tracker().find(id)->robot, tcf_msg_TASK_CANCELLED,
                                   truth.step);
      }
      channels.set_added_tasks(online.added_tasks());
      channels.publish_replan(outcome.record);
      planner.publish_status(
          {tcf_msg_MISSION_RUNNING, online.tracker().done_count(), "", truth.step});
      log::info(
          "plan {} at step {} ({}): {} tasks moved, {} added, {} cancelled, {} "
          "unallocatable, {:.1f} ms",
          outcome.record.plan_id, truth.step, outcome.record.reason, outcome.record.moved.size(),
          outcome.record.added.size(), outcome.record.cancelled.size(),
          outcome.record.unallocatable.size(), outcome.record.runtime_s * 1e3);
      for (const auto& [robot, ids] : outcome.sequences) {
        log::info("  r{}: [{}]", robot, fmt::join(ids, ", "));
      }
    }
    for (const TaskRequestReplyOut& reply : outcome.replies) online.remember_reply(reply);
    // A hold that changed nothing (most POI holds) needs no journal: a restarted
    // coordinator answering it again finds the same nothing.
    if (outcome.replanned || !outcome.replies.empty()) save_journal();
    channels.release(online.plan_id(), truth.step);
    for (const TaskRequestReplyOut& reply : outcome.replies) channels.reply(reply);
  }

  // A robot whose fleet/state liveliness ended is lost (DESIGN.md): the sim stops waiting
  // for it and holds for the re-plan, which may come sooner than its step timeout.
  void declare_silent_robots() {
    const auto& truth = monitor.truth();
    std::vector<int> silent;
    const auto now = Clock::now();
    std::erase_if(silent_since, [&](const auto& entry) {
      return !monitor.liveliness_lost().contains(entry.first);
    });
    for (const int id : monitor.liveliness_lost()) {
      if (truth && truth->lost.contains(id)) continue;
      // A restarted agent's first state ends the silence (the monitor forgets the robot).
      const auto since = silent_since.try_emplace(id, now).first->second;
      if (std::chrono::duration<double>(now - since).count() >= config.liveliness_grace_s) {
        silent.push_back(id);
      }
    }
    if (silent.empty() || silent == declared_lost) return;
    declared_lost = silent;
    log::error("fleet/state liveliness of robots [{}] ended: reporting them lost",
               fmt::join(silent, ", "));
    channels.declare_lost(planner.plan_id(), silent);
  }

  void print_progress(Clock::time_point start) {
    const double wall = seconds_since(start);
    const long long step = monitor.truth() ? monitor.truth()->step : 0;
    std::printf(
        "[coordinator] step %lld (t = %.1f s): %d/%zu tasks done, %zu lost, plan %d, %.0f "
        "steps/s\n",
        step, monitor.truth() ? monitor.truth()->time_s : 0.0, online.tracker().done_count(),
        online.tracker().tasks().size(), online.lost().size(), online.plan_id(),
        wall > 0 ? step / wall : 0.0);
    std::fflush(stdout);
  }

  // What each live robot does against its plan (fleet/state and the task book), for the
  // stall detector: once per second of simulated time, O(robots).
  void watch_progress(ProgressWatch& watch, const TruthView& truth) {
    watch.observe_done(online.tracker().done_count(), truth.time_s);
    for (const auto& [id, robot] : monitor.robots()) {
      if (online.lost().contains(id) || truth.lost.contains(id)) continue;
      RobotProgress now;
      now.task_id = robot.current_task;
      const TaskRecord* record = now.task_id >= 0 ? online.tracker().find(now.task_id) : nullptr;
      const int index = record != nullptr ? mission().task_index(now.task_id) : -1;
      if (index >= 0) {
        now.phase = record->phase;
        const Eigen::Vector3d& goal = mission().tasks[static_cast<std::size_t>(index)].location;
        now.distance_m = (robot.position_m - goal).head<2>().norm();
      }
      watch.observe(id, now, truth.time_s);
    }
  }

  // Follows the mission until the sim's last snapshot or a timeout; returns the reason.
  std::string follow(Clock::time_point start) {
    MissionTracker& tracker = online.tracker();
    auto last_progress = Clock::now();
    auto last_truth_change = Clock::now();
    long long last_step = -1;
    long long last_hold = online.last_hold_step();
    bool aborted = false;
    ProgressWatch progress(config.stall_timeout_s);
    double watched_at_s = -1.0;
    for (;;) {
      waitset.wait(std::chrono::duration<double>(0.2));
      monitor.poll(&tracker);
      take_requests();
      declare_silent_robots();
      const auto& truth = monitor.truth();
      if (truth && truth->step != last_step) {
        last_step = truth->step;
        last_truth_change = Clock::now();
      }
      if (truth && truth->finished) return "sim stopped: " + truth->end_reason;
      if (truth && truth->hold && truth->step > last_hold) {
        last_hold = truth->step;
        answer_hold(*truth);
        last_truth_change = Clock::now();
      }
      if (truth && (watched_at_s < 0.0 || truth->time_s >= watched_at_s + 1.0)) {
        watched_at_s = truth->time_s;
        watch_progress(progress, *truth);
      }
      if (!aborted && truth && mission().time_limit_s && truth->time_s >= *mission().time_limit_s) {
        aborted = true;  // the sim stops at this status and its last snapshot ends follow()
        const std::string reason = fmt::format(
            "time limit: the mission's time_limit_s of {:g} s of simulated time is reached",
            *mission().time_limit_s);
        log::error("{}", reason);
        planner.publish_status({tcf_msg_MISSION_ABORTED, tracker.done_count(), reason});
      }
      if (!aborted && truth && progress.stalled(truth->time_s)) {
        aborted = true;
        const std::string reason = fmt::format(
            "stalled: no robot made progress against its plan in {} s of simulated time (no "
            "task done, no task phase changed, no robot closer to its next task)",
            config.stall_timeout_s);
        log::error("{}", reason);
        planner.publish_status(
            {tcf_msg_MISSION_ABORTED, tracker.done_count(), reason, truth->step});
      }
      if (seconds_since(last_progress) >= config.progress_period_s) {
        print_progress(start);
        last_progress = Clock::now();
      }
      if (dds::stop_requested()) return "interrupted by a stop signal";
      if (seconds_since(start) >= config.mission_timeout_s) {
        return fmt::format("mission timeout of {} s", config.mission_timeout_s);
      }
      if (seconds_since(last_truth_change) >= config.silence_timeout_s) {
        return fmt::format("no progress from the sim for {} s", config.silence_timeout_s);
      }
    }
  }

  // Statuses travel separately from the sim's snapshot: give the last ones a moment.
  void drain() {
    const auto start = Clock::now();
    while (seconds_since(start) < kDrainTimeoutS && !dds::stop_requested()) {
      monitor.poll(&online.tracker());
      if (seconds_since(start) < kDrainSettleS) {  // estimates and statuses still in flight
        waitset.wait(std::chrono::duration<double>(0.05));
        continue;
      }
      bool missing = false;
      for (const TaskRecord& r : online.tracker().tasks()) {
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

  std::string journal_path() const {
    return (std::filesystem::path(config.out_dir) / "coordinator_journal.json").string();
  }

  // Journaled before every release of a hold that changed the plan and every reply, so a
  // restarted coordinator never answers a hold or a request twice differently.
  void save_journal() {
    header.hold_counter = channels.hold_counter();
    std::filesystem::create_directories(config.out_dir);
    // First the POI samples of robots newly lost (their agents stop, and their latched
    // samples with them; a hold has waited for every estimate they wrote): the journal that
    // names them lost then never comes without them.
    if (online.lost() != lost_pois_saved) {
      write_report(lost_pois_to_json(monitor.pois(), online.lost()), lost_pois_path());
      lost_pois_saved = online.lost();
    }
    write_report(journal_to_json(header, online, planner.result()), journal_path());
  }

  std::string lost_pois_path() const {
    return (std::filesystem::path(config.out_dir) / "coordinator_lost_pois.json").string();
  }

  // The lost robots' POI samples, as save_journal() kept them.
  void restore_lost_robots_pois() {
    const std::string path = lost_pois_path();
    if (!std::filesystem::exists(path)) return;
    try {
      const nlohmann::json json = read_journal(path);
      restore_lost_pois(json, monitor.pois());
      lost_pois_saved = json.at("robots").get<std::set<int>>();
    } catch (const nlohmann::json::exception& e) {
      throw InputError(fmt::format("{}: malformed: {}", path, e.what()));
    }
  }

  // --resume: the mission as the journal and DDS have it; nothing running is re-planned.
  void resume() {
    const std::string path = journal_path();
    const nlohmann::json journal = read_journal(path);
    try {
      header = restore_journal(journal, online);
      planner.set_result(allocation_from_json(journal.at("allocation")));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(fmt::format("{}: malformed journal: {}", path, e.what()));
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: malformed journal: {}", path, e.what()));
    }
    restore_lost_robots_pois();
    ++header.restarts;
    channels.set_hold_counter(header.hold_counter);
    channels.set_added_tasks(online.added_tasks());
    std::map<int, std::vector<int>> sequences;
    std::map<int, double> usage;
    for (const Robot& robot : mission().robots) {
      if (!online.lost().contains(robot.id)) {
        sequences[robot.id] = online.tracker().sequence_of(robot.id);
      }
    }
    for (const alloc::RobotPlan& p : planner.result().robots) usage[p.robot_id] = p.usage;
    const long long plan_step = std::max(online.last_hold_step(), 0LL);
    planner.publish_plan(online.plan_id(), sequences, usage, plan_step);  // the same plan again
    planner.publish_status({tcf_msg_MISSION_RUNNING, online.tracker().done_count(), "", plan_step});
    // A release written just before the crash may have died with its writer.
    if (online.last_hold_step() >= 0) channels.release(online.plan_id(), online.last_hold_step());
    save_journal();
    log::info("resumed plan {} (restart {}): {} tasks, {} re-plans so far", online.plan_id(),
              header.restarts, online.tracker().tasks().size(), online.replans().size());
  }

  static double unix_now_s() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
        .count();
  }

  int run() {
    if (config.resume) {
      resume();
    } else {
      if (!wait_for_announces()) return kExitBadInput;
      allocate();
      planner.publish_sequences();
      header.started_unix_s = unix_now_s();
      std::filesystem::remove(lost_pois_path());  // an earlier mission's in this folder
      save_journal();
      log::info("plan {} published; mission running", planner.plan_id());
    }
    const auto start = Clock::now();
    const std::string reason = follow(start);
    const double wall_time_s = unix_now_s() - header.started_unix_s;
    drain();

    const MissionTracker& tracker = online.tracker();
    ReportInputs in;
    in.scenario = &mission();
    in.allocation = &planner.result();
    in.tracker = &tracker;
    in.online = &online;
    in.request_timings = &channels.timings();
    in.truth = monitor.truth() ? &*monitor.truth() : nullptr;
    in.robots = &monitor.robots();
    if (in.truth != nullptr) in.lost_robots.assign(in.truth->lost.begin(), in.truth->lost.end());
    in.seed = config.seed;
    in.coordinator_restarts = header.restarts;
    const std::string restarts_path =
        (std::filesystem::path(config.out_dir) / "logs" / "restarts.json").string();
    try {
      in.restarts = read_process_restarts(restarts_path);
    } catch (const InputError& e) {
      log::error("{} (the report counts no sim or agent restart)", e.what());
    }
    in.constraints = config.allocation.problem.constraints;
    in.legs = config.allocation.problem.legs.get();
    in.wall_time_s = wall_time_s;
    in.announce_wall_s = announce_wall_s;
    in.end_reason = reason;
    for (const auto& [key, estimate] : monitor.poi_estimates())
      in.poi_estimates.push_back(estimate);
    in.poi_detections = monitor.poi_detections();
    in.ground_truth_pois =
        config.ground_truth_pois.empty() ? mission().pois : config.ground_truth_pois;
    const nlohmann::json report = make_report(in);
    std::filesystem::create_directories(config.out_dir);
    const std::string path = (std::filesystem::path(config.out_dir) / "report.json").string();
    write_report(report, path);

    const bool completed = tracker.completed();
    planner.publish_status({completed ? tcf_msg_MISSION_FINISHED : tcf_msg_MISSION_ABORTED,
                            tracker.done_count(), reason, report["steps"].get<long long>()});
    print_progress(start);
    std::printf(
        "[coordinator] %s: %d/%zu tasks done, %lld steps in %.2f s (%.0f steps/s), "
        "report %s\n",
        completed ? "mission completed" : "mission NOT completed", tracker.done_count(),
        tracker.tasks().size(), static_cast<long long>(report["steps"]), wall_time_s,
        static_cast<double>(report["step_rate_hz"]), path.c_str());
    std::fflush(stdout);
    return completed ? kExitCompleted : kExitIncomplete;
  }

  CoordinatorConfig config;
  OnlineMission online;
  SystemMonitor monitor;
  MissionPlanner planner;
  OnlineChannels channels;
  dds::WaitSet waitset;
  JournalHeader header;
  std::vector<int> declared_lost;                 // robots reported lost on sim/control
  std::map<int, Clock::time_point> silent_since;  // liveliness lost, not declared yet
  long long hold_requested_at = 0;                // truth step when the last hold was requested
  std::set<int> lost_pois_saved;                  // lost robots in coordinator_lost_pois.json
  std::set<int> estimates_given_up;  // lost robots whose missing estimates will not come
  double announce_wall_s = 0.0;      // coordinator start -> every robot announced, s
};

Coordinator::Coordinator(const dds::Participant& participant, const Scenario& scenario,
                         const CoordinatorConfig& config)
    : impl_(std::make_unique<Impl>(participant, scenario, config)) {}

Coordinator::~Coordinator() = default;

int Coordinator::run() { return impl_->run(); }

}  // namespace tcf::mission
