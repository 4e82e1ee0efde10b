#include "sim/lockstep.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>
#include <set>
#include <thread>

#include "common/core/clock.hpp"
#include "common/dds/arrival_gate.hpp"
#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sample_check.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/shutdown.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/topic_names.hpp"
#include "common/dds/waitset.hpp"
#include "sim/agent_hosts.hpp"
#include "sim/command_inbox.hpp"
#include "sim/control_inbox.hpp"
#include "sim/truth_publisher.hpp"

namespace tcf::sim {

using Clock = std::chrono::steady_clock;
// WaitSet args of the readers other than the commands (those carry their robot's index).
constexpr dds_attach_t kMissionArg = -1;
constexpr dds_attach_t kControlArg = -2;
constexpr dds_attach_t kCommandsArg = -3;
// How long the sim waits at its end for every reader to acknowledge the final snapshot: its
// history dies with the sim's writers, so an agent or coordinator that has not taken it by
// then never learns that the mission ended. On loopback acknowledgements take milliseconds;
// 3 s covers a loaded machine and still bounds the exit when a reader is gone for good.
constexpr double kFinalAckTimeoutS = 3.0;

struct Lockstep::Impl {
  Impl(const dds::Participant& participant, const Scenario& scenario, World& world,
       TrajectoryLog& log, const LockstepParams& params, StepHook hook, Checkpointing checkpointing)
      : world(world),
        log(log),
        params(params),
        hook(std::move(hook)),
        checkpointing(std::move(checkpointing)),
        participant(participant),
        inbox(participant, scenario),
        hosts(participant, scenario, inbox.readers()),
        control(participant),
        truth(participant, world),
        mission_topic(participant, topics::kMissionStatus),
        mission_reader(participant, mission_topic, dds::qos::latched()),
        waitset(participant),
        commands_arrived(participant),
        reports(world.bodies().size()),
        revisions_at_hold(world.bodies().size(), 0) {
    // Commands wake the sim once all that it waits for have come (not once per command),
    // and name their robots' indices, so a step takes only what came.
    const std::vector<dds_entity_t> commands = inbox.readers();
    for (std::size_t i = 0; i < commands.size(); ++i) {
      commands_arrived.watch(commands[i], static_cast<int>(i));
    }
    host_commands_index = static_cast<int>(commands.size());
    commands_arrived.watch(inbox.host_reader(), host_commands_index);
    waitset.attach(commands_arrived.condition(), kCommandsArg);
    waitset.attach(mission_reader.data_available(), kMissionArg);
    waitset.attach(control.data_available(), kControlArg);
  }

  // Reads mission/status: remembers the running plan, returns an end reason when the
  // coordinator ended the mission of plan_id.
  std::optional<std::string> poll_mission() {
    std::optional<std::string> ended;
    mission_reader.take_each([&](const tcf_msg_MissionStatus& msg) {
      if (auto reason = dds::check_sample(msg)) {
        log::error("rejected mission/status: {}", *reason);
        return;
      }
      if (msg.state == tcf_msg_MISSION_RUNNING && plan_id == 0 && msg.plan_id > 0) {
        plan_id = msg.plan_id;
      }
      if (plan_id != 0 && msg.plan_id >= plan_id &&
          (msg.state == tcf_msg_MISSION_FINISHED || msg.state == tcf_msg_MISSION_ABORTED)) {
        ended = "coordinator ended the mission: " + dds::text(msg.reason);
      }
    });
    return ended;
  }

  void mark_lost(int robot_id, const char* why) {
    for (std::size_t i = 0; i < world.bodies().size(); ++i) {
      if (world.bodies()[i].id != robot_id || world.bodies()[i].lost) continue;
      log::error("robot {} lost at step {}: {}", robot_id, world.step(), why);
      world.set_lost(static_cast<int>(i));
      reports[i].phase = tcf_msg_PHASE_IDLE;
      replan_due = true;
    }
  }

  // Takes sim/control: robots the coordinator found lost, a new hold request.
  void poll_control() {
    if (!control.poll()) return;
    const ControlState& c = *control.state();
    for (const int id : c.lost_robots) mark_lost(id, "its fleet/state liveliness ended");
    if (c.hold_request != last_hold_request) {
      last_hold_request = c.hold_request;
      hold_requested = true;
    }
  }

  // Only delays the first step: what happens at each step does not change.
  void wait_for_gate() const {
    if (params.start_gate_file.empty()) return;
    const auto deadline = Clock::now() + std::chrono::duration<double>(params.start_gate_timeout_s);
    while (!std::filesystem::exists(params.start_gate_file)) {
      if (dds::stop_requested()) return;
      if (Clock::now() >= deadline) {
        log::warn("no {} after {} s: stepping without it", params.start_gate_file,
                  params.start_gate_timeout_s);
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  void wait_for_start() {
    const auto deadline = Clock::now() + std::chrono::duration<double>(params.start_timeout_s);
    while (plan_id == 0) {
      // RUNNING and ABORTED may come in one batch: keep the end, or the sim would run a
      // mission its coordinator has already given up.
      ended_before_start = poll_mission();
      if (plan_id != 0) break;
      if (dds::stop_requested()) throw StartTimeout("stopped before a mission started");
      if (Clock::now() >= deadline) {
        throw StartTimeout(fmt::format(
            "no mission started on mission/status within {} s (is the coordinator running "
            "in this DDS domain?)",
            params.start_timeout_s));
      }
      waitset.wait(deadline - Clock::now());
    }
    // A hold request written before the start was for the start itself.
    if (control.poll()) last_hold_request = control.state()->hold_request;
    log::info("mission plan {} running: stepping with dt = {} s", plan_id, world.dt_s());
  }

  bool new_estimates() const {
    for (std::size_t i = 0; i < reports.size(); ++i) {
      if (reports[i].poi_revision != revisions_at_hold[i]) return true;
    }
    return false;
  }

  // Does step k need a hold? Applies the faults scripted for k first.
  bool hold_due(long long k) {
    for (const int id : params.holds.failures(k)) mark_lost(id, "fault injected");
    poll_control();
    return replan_due || hold_requested || params.holds.events_at.contains(k) ||
           params.holds.poi_due(k, last_hold_step, new_estimates());
  }

  // The sim/truth snapshot of this step, without camera frames.
  SnapshotContent snapshot(SnapshotKind kind) const {
    SnapshotContent content;
    content.kind = kind;
    content.plan_id = plan_id;
    content.reports = reports;
    content.done_tasks = done;
    return content;
  }

  // Publishes the hold of step k and waits for the coordinator's release. Returns an end
  // reason when the mission ended or a stop was requested meanwhile.
  std::optional<std::string> hold(long long k) {
    truth.publish(world, snapshot(SnapshotKind::kHold));
    const auto deadline = Clock::now() + std::chrono::duration<double>(params.hold_timeout_s);
    bool asked_again = false;  // a hold request the release does not answer
    for (;;) {
      poll_control();
      if (auto ended = poll_mission()) return ended;
      const auto& c = control.state();
      if (c && c->release_step == k && c->plan_id >= plan_id) {
        if (c->plan_id != plan_id) log::info("step {}: plan {} -> {}", k, plan_id, c->plan_id);
        plan_id = c->plan_id;
        inbox.add_task_ids(c->added_tasks);
        added_task_ids.insert(c->added_tasks.begin(), c->added_tasks.end());
        // A request the coordinator took after this hold's re-plan asked for a hold that
        // may have come in the same sample as the release: it is the next step's hold.
        asked_again = c->hold_request != c->released_hold_request;
        break;
      }
      if (dds::stop_requested()) return "interrupted by a stop signal";
      if (Clock::now() >= deadline) {
        log::error("no answer to the hold at step {} within {} s: going on with plan {}", k,
                   params.hold_timeout_s, plan_id);
        break;
      }
      waitset.wait(deadline - Clock::now());
    }
    replan_due = false;
    hold_requested = asked_again;
    last_hold_step = k;
    for (std::size_t i = 0; i < reports.size(); ++i) revisions_at_hold[i] = reports[i].poi_revision;
    ++holds;
    return std::nullopt;
  }

  // Agent processes that said hello since the last step get their robots' truth and
  // commands batched from this step on (the same contents: the trajectory does not change).
  void poll_hosts() {
    lost_flags.resize(world.bodies().size());
    for (std::size_t i = 0; i < lost_flags.size(); ++i) lost_flags[i] = world.bodies()[i].lost;
    for (const AgentHost& host : hosts.poll(lost_flags)) {
      truth.add_host(participant, host);
      host_ids.push_back(host.host_id);
    }
  }

  // The lockstep's part of a checkpoint, in `saved` (reused from step to step).
  const LockstepState& capture(bool finished, const std::string& end_reason) {
    LockstepState& s = saved;
    s.reports = reports;
    s.done = done;
    s.failed = failed;
    s.newly_done = newly_done;
    s.newly_failed = newly_failed;
    s.plan_id = plan_id;
    s.replan_due = replan_due;
    s.hold_requested = hold_requested;
    s.last_hold_request = last_hold_request;
    s.last_hold_step = last_hold_step;
    s.revisions_at_hold = revisions_at_hold;
    s.holds = holds;
    s.added_task_ids.assign(added_task_ids.begin(), added_task_ids.end());
    s.host_ids = host_ids;
    s.finished = finished;
    s.end_reason = end_reason;
    return s;
  }

  void restore(const LockstepState& s) {
    reports = s.reports;
    done = s.done;
    failed = s.failed;
    newly_done = s.newly_done;
    newly_failed = s.newly_failed;
    plan_id = s.plan_id;
    replan_due = s.replan_due;
    hold_requested = s.hold_requested;
    last_hold_request = s.last_hold_request;
    last_hold_step = s.last_hold_step;
    revisions_at_hold = s.revisions_at_hold;
    holds = s.holds;
    added_task_ids = std::set<int>(s.added_task_ids.begin(), s.added_task_ids.end());
    inbox.add_task_ids(s.added_task_ids);
    // The latched sim/control sample is read at the step's hold check, as it was: its hold
    // request counts only when it is not last_hold_request's.
    wait_for_hosts(s.host_ids);
    log::info("resumed at step {} (plan {}): {} tasks done, {} holds so far", world.step(), plan_id,
              done.size(), holds);
  }

  // A resumed sim batches the robots of the hosts it had before it steps on: their answer
  // to this step may be latched in a batch, which only an accepted host's is taken from.
  // A host that is not back within a step timeout has its robots lost anyway.
  void wait_for_hosts(const std::vector<int>& ids) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(params.step_timeout_s);
    auto missing = [&] {
      return std::any_of(ids.begin(), ids.end(),
                         [&](int id) { return hosts.claims().find(id) == nullptr; });
    };
    for (poll_hosts(); missing(); poll_hosts()) {
      if (dds::stop_requested() || Clock::now() >= deadline) {
        log::warn(
            "resumed without every agent host of before: their robots use their own "
            "topics until they say hello");
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }

  // Robots still to answer step k, and the samples that can answer them: one per robot on
  // its own topic, one per agent host with a robot still to answer.
  struct Pending {
    std::size_t robots = 0;
    std::size_t sources = 0;
  };
  Pending count_pending() {
    Pending pending;
    host_waiting.assign(hosts.claims().size(), 0);
    for (std::size_t i = 0; i < world.bodies().size(); ++i) {
      if (world.bodies()[i].lost || inbox.answer(static_cast<int>(i))) continue;
      ++pending.robots;
      const int host = hosts.claims().host_of(i);
      if (host < 0) {
        ++pending.sources;
      } else if (!host_waiting[static_cast<std::size_t>(host)]) {
        host_waiting[static_cast<std::size_t>(host)] = 1;
        ++pending.sources;
      }
    }
    return pending;
  }

  void collect_arrived(long long k) {
    for (const int index : arrived) {
      if (index == host_commands_index) {
        inbox.collect_hosts(k, plan_id, hosts.claims());
      } else {
        inbox.collect_one(static_cast<std::size_t>(index), k, plan_id);
      }
    }
  }

  // Waits until every live robot answered step k; marks the silent ones lost. Returns an
  // end reason when the mission ended or a stop was requested meanwhile.
  std::optional<std::string> gather(long long k, double timeout_s) {
    inbox.clear();
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
    commands_arrived.drain(&arrived);  // whatever came so far, the full collect takes
    // Hosted robots answer in their host's batch: their own readers get nothing to take
    // (what does come is noted by the gate and taken below).
    for (std::size_t i = 0; i < world.bodies().size(); ++i) {
      if (hosts.claims().host_of(i) < 0) inbox.collect_one(i, k, plan_id);
    }
    inbox.collect_hosts(k, plan_id, hosts.claims());
    for (;;) {
      if (auto ended = poll_mission()) return ended;
      poll_control();  // a robot the coordinator found lost is not waited for
      // O(robots) per wake-up, and a step wakes the sim about once.
      const Pending pending = count_pending();
      if (pending.robots == 0) return std::nullopt;
      if (dds::stop_requested()) return "interrupted by a stop signal";
      if (Clock::now() >= deadline) break;
      commands_arrived.arm(pending.sources);
      waitset.wait(deadline - Clock::now());
      commands_arrived.drain(&arrived);
      collect_arrived(k);
    }
    for (std::size_t i = 0; i < world.bodies().size(); ++i) {
      const Body& body = world.bodies()[i];
      if (body.lost || inbox.answer(static_cast<int>(i))) continue;
      mark_lost(
          body.id,
          fmt::format("did not answer step {} within {} s, held still", k, timeout_s).c_str());
    }
    return std::nullopt;
  }

  // Applies the answers of step k: reports, done set, log line, inputs for the step.
  void apply_answers() {
    const std::size_t n = world.bodies().size();
    inputs.assign(n, motion::ControlInput{});
    done_now.resize(n);
    for (auto& ids : done_now) ids.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const auto& answer = inbox.answer(static_cast<int>(i));
      if (!answer || world.bodies()[i].lost) continue;
      inputs[i] = answer->input;
      reports[i] = {answer->task_id, answer->phase, answer->usage_m, answer->sequence_complete,
                    answer->poi_revision};
      for (const int id : answer->done_tasks) {
        if (!std::binary_search(done.begin(), done.end(), id)) done_now[i].push_back(id);
      }
    }
    newly_done.clear();
    newly_failed.clear();
    for (std::size_t i = 0; i < n; ++i) {
      for (const int id : done_now[i]) {
        if (!std::binary_search(done.begin(), done.end(), id)) {
          done.insert(std::upper_bound(done.begin(), done.end(), id), id);
          newly_done.push_back(id);
        }
      }
      const auto& answer = inbox.answer(static_cast<int>(i));
      if (!answer || world.bodies()[i].lost) continue;
      for (const int id : answer->failed_tasks) {
        if (!std::binary_search(failed.begin(), failed.end(), id)) {
          failed.insert(std::upper_bound(failed.begin(), failed.end(), id), id);
          newly_failed.push_back(id);
        }
      }
    }
    std::sort(newly_done.begin(), newly_done.end());
    std::sort(newly_failed.begin(), newly_failed.end());
    log.write_step(world, log_reports(&done_now));
  }

  // The log's rows of this step, in rows_ (reused: no allocation per step once warmed up).
  const std::vector<AgentReport>& log_reports(std::vector<std::vector<int>>* done_ids = nullptr) {
    rows.resize(reports.size());
    for (std::size_t i = 0; i < reports.size(); ++i) {
      rows[i].task_id = reports[i].task_id;
      rows[i].phase = phase_name(reports[i].phase);
      rows[i].done_now.clear();
      if (done_ids != nullptr && i < done_ids->size()) rows[i].done_now.swap((*done_ids)[i]);
    }
    return rows;
  }

  std::optional<std::string> finished_reason(long long k) const {
    // A re-plan, a request or a scripted event still to come may give the robots work.
    if (replan_due || hold_requested || params.holds.pending_after(k)) return std::nullopt;
    if (params.holds.poi_period_steps > 0 && new_estimates()) return std::nullopt;
    bool any_live = false;
    for (std::size_t i = 0; i < reports.size(); ++i) {
      if (world.bodies()[i].lost) continue;
      any_live = true;
      if (!reports[i].sequence_complete) return std::nullopt;
    }
    return any_live ? "every live robot completed its sequence" : "every robot is lost";
  }

  LockstepResult run() {
    const LockstepState* resume = checkpointing.resume;
    if (resume != nullptr) {
      restore(*resume);
    } else {
      wait_for_start();
      wait_for_gate();
    }
    const auto start = Clock::now();
    const long long first_step = world.step();
    std::string reason;
    if (ended_before_start) reason = *ended_before_start;
    const bool logged_end = resume != nullptr && resume->finished;
    if (logged_end) reason = resume->end_reason;
    // A resumed step's hold decision was made before its checkpoint: it is not made again.
    bool hold_decided = resume != nullptr;
    while (!ended_before_start && !logged_end) {
      const long long k = world.step();
      if (!hold_decided && hold_due(k)) {
        if (auto ended = hold(k)) {
          reason = *ended;
          break;
        }
      }
      hold_decided = false;
      // After the hold decision, before the step's snapshot: whether step k held is in the
      // checkpoint. Saved before the decision, a resumed sim decided again and held at k
      // when the killed one had read the hold request only while gathering k (it would
      // have held at k + 1); the coordinator ignores a hold of a step whose snapshot it
      // already has, and the mission stalled (chaos: gen30, a request burst, a sim kill).
      if (checkpointing.save) checkpointing.save(capture(false, ""));
      poll_hosts();
      const std::vector<bool> frames = hook ? hook(world) : std::vector<bool>();
      SnapshotContent step = snapshot(SnapshotKind::kStep);
      step.camera_frames = &frames;
      truth.publish(world, step);
      truth.publish_local(world, {SnapshotKind::kStep, newly_done, newly_failed, ""});
      const double timeout = k == 0 ? params.start_timeout_s : params.step_timeout_s;
      if (auto ended = gather(k, timeout)) {
        reason = *ended;
        break;
      }
      apply_answers();
      if (auto finished = finished_reason(k)) {
        reason = *finished;
        break;
      }
      if (k + 1 > params.max_steps) {
        reason = fmt::format("reached max steps {}", params.max_steps);
        break;
      }
      world.advance(inputs);
      if (params.max_rate_hz > 0.0) {
        std::this_thread::sleep_until(
            start + std::chrono::duration_cast<Clock::duration>(
                        std::chrono::duration<double>((k + 1 - first_step) / params.max_rate_hz)));
      }
    }
    // The log is complete on disk before anyone learns that the mission ended.
    if (!logged_end) {
      log.write_end(world, log_reports(), reason);
      if (checkpointing.save) checkpointing.save(capture(true, reason));
    }
    SnapshotContent last = snapshot(SnapshotKind::kFinal);
    last.end_reason = reason;
    truth.publish(world, last);
    truth.publish_local(world, {SnapshotKind::kFinal, newly_done, newly_failed, reason});
    LockstepResult result;
    result.steps = world.step();
    result.end_reason = reason;
    result.wall_time_s = seconds_since(start);
    result.holds = holds;
    for (const Body& body : world.bodies()) {
      if (body.lost) result.lost_robots.push_back(body.id);
    }
    truth.wait_for_acks(kFinalAckTimeoutS);
    return result;
  }

  World& world;
  TrajectoryLog& log;
  LockstepParams params;
  StepHook hook;
  Checkpointing checkpointing;
  const dds::Participant& participant;
  CommandInbox inbox;
  AgentHosts hosts;  // agent processes hosting several robots
  ControlInbox control;
  TruthPublisher truth;
  dds::Topic<tcf_msg_MissionStatus> mission_topic;
  dds::Reader<tcf_msg_MissionStatus> mission_reader;
  dds::WaitSet waitset;
  dds::ArrivalGate commands_arrived;  // after inbox: stops its listeners before the readers go
  std::vector<RobotReport> reports;   // per body index
  std::vector<int> done;              // sorted task ids reported done
  std::vector<int> failed;            // sorted task ids reported failed
  // Found in the answers of the last step, sorted: what r<i>/truth of the next step carries.
  std::vector<int> newly_done, newly_failed;
  int plan_id = 0;
  std::optional<std::string> ended_before_start;  // the mission ended as it started
  bool replan_due = false;                        // a robot was lost since the last hold
  bool hold_requested = false;                    // the coordinator asked for a hold
  long last_hold_request = 0;
  long long last_hold_step = 0;
  std::vector<int> revisions_at_hold;  // per body: poi_revision at the last hold
  int holds = 0;
  std::set<int> added_task_ids;              // released with holds (checkpoint)
  std::vector<int> host_ids;                 // agent hosts accepted (checkpoint)
  LockstepState saved;                       // the last checkpoint's state, reused
  std::vector<int> arrived;                  // robot indices of the last drain, reused
  int host_commands_index = 0;               // arrival index of sim/host_cmd_vel
  std::vector<char> lost_flags;              // per body, for poll_hosts
  std::vector<char> host_waiting;            // per host: a robot of it still to answer
  std::vector<motion::ControlInput> inputs;  // per step, reused
  std::vector<AgentReport> rows;             // the log's rows of a step, reused
  std::vector<std::vector<int>> done_now;    // per step, reused
};

Lockstep::Lockstep(const dds::Participant& participant, const Scenario& scenario, World& world,
                   TrajectoryLog& log, const LockstepParams& params, StepHook before_truth,
                   Checkpointing checkpointing)
    : impl_(std::make_unique<Impl>(participant, scenario, world, log, params,
                                   std::move(before_truth), std::move(checkpointing))) {}

Lockstep::~Lockstep() = default;

LockstepResult Lockstep::run() { return impl_->run(); }

}  // namespace tcf::sim
