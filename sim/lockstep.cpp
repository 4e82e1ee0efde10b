#include "sim/lockstep.hpp"

#include <algorithm>
#include <thread>

#include "common/core/clock.hpp"
#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/shutdown.hpp"
#include "common/dds/topic_names.hpp"
#include "sim/lockstep_impl.hpp"

namespace tcf::sim {

Lockstep::Impl::Impl(const dds::Participant& participant, const Scenario& scenario, World& world,
                     TrajectoryLog& log, const LockstepParams& params, StepHook hook,
                     Checkpointing checkpointing)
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
      commands_arrived(participant) {
  state.reports.resize(world.bodies().size());
  state.revisions_at_hold.assign(world.bodies().size(), 0);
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

Lockstep::Impl::Pending Lockstep::Impl::count_pending() {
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

void Lockstep::Impl::collect_arrived(long long k) {
  for (const int index : arrived) {
    if (index == host_commands_index) {
      inbox.collect_hosts(k, state.plan_id, hosts.claims());
    } else {
      inbox.collect_one(static_cast<std::size_t>(index), k, state.plan_id);
    }
  }
}

// Waits until every live robot answered step k; marks the silent ones lost. Returns an
// end reason when the mission ended or a stop was requested meanwhile.
std::optional<std::string> Lockstep::Impl::gather(long long k, double timeout_s) {
  inbox.clear();
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  commands_arrived.drain(&arrived);  // whatever came so far, the full collect takes
  // Hosted robots answer in their host's batch: their own readers get nothing to take
  // (what does come is noted by the gate and taken below).
  for (std::size_t i = 0; i < world.bodies().size(); ++i) {
    if (hosts.claims().host_of(i) < 0) inbox.collect_one(i, k, state.plan_id);
  }
  inbox.collect_hosts(k, state.plan_id, hosts.claims());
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
    mark_lost(body.id,
              fmt::format("did not answer step {} within {} s, held still", k, timeout_s).c_str());
  }
  return std::nullopt;
}

// Applies the answers of step k: reports, done set, log line, inputs for the step.
void Lockstep::Impl::apply_answers() {
  const std::size_t n = world.bodies().size();
  inputs.assign(n, motion::ControlInput{});
  done_now.resize(n);
  for (auto& ids : done_now) ids.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& answer = inbox.answer(static_cast<int>(i));
    if (!answer || world.bodies()[i].lost) continue;
    inputs[i] = answer->input;
    state.reports[i] = {answer->task_id, answer->phase, answer->usage_m, answer->sequence_complete,
                        answer->poi_revision};
    for (const int id : answer->done_tasks) {
      if (!std::binary_search(state.done.begin(), state.done.end(), id)) done_now[i].push_back(id);
    }
  }
  state.newly_done.clear();
  state.newly_failed.clear();
  for (std::size_t i = 0; i < n; ++i) {
    for (const int id : done_now[i]) {
      if (!std::binary_search(state.done.begin(), state.done.end(), id)) {
        state.done.insert(std::upper_bound(state.done.begin(), state.done.end(), id), id);
        state.newly_done.push_back(id);
      }
    }
    const auto& answer = inbox.answer(static_cast<int>(i));
    if (!answer || world.bodies()[i].lost) continue;
    for (const int id : answer->failed_tasks) {
      if (!std::binary_search(state.failed.begin(), state.failed.end(), id)) {
        state.failed.insert(std::upper_bound(state.failed.begin(), state.failed.end(), id), id);
        state.newly_failed.push_back(id);
      }
    }
  }
  std::sort(state.newly_done.begin(), state.newly_done.end());
  std::sort(state.newly_failed.begin(), state.newly_failed.end());
  log.write_step(world, log_reports(&done_now));
}

// The log's rows of this step, in rows_ (reused: no allocation per step once warmed up).
const std::vector<AgentReport>& Lockstep::Impl::log_reports(
    std::vector<std::vector<int>>* done_ids) {
  rows.resize(state.reports.size());
  for (std::size_t i = 0; i < state.reports.size(); ++i) {
    rows[i].task_id = state.reports[i].task_id;
    rows[i].phase = phase_name(state.reports[i].phase);
    rows[i].done_now.clear();
    if (done_ids != nullptr && i < done_ids->size()) rows[i].done_now.swap((*done_ids)[i]);
  }
  return rows;
}

std::optional<std::string> Lockstep::Impl::finished_reason(long long k) const {
  // A re-plan, a request or a scripted event still to come may give the robots work.
  if (state.replan_due || state.hold_requested || params.holds.pending_after(k))
    return std::nullopt;
  if (params.holds.poi_period_steps > 0 && new_estimates()) return std::nullopt;
  bool any_live = false;
  for (std::size_t i = 0; i < state.reports.size(); ++i) {
    if (world.bodies()[i].lost) continue;
    any_live = true;
    if (!state.reports[i].sequence_complete) return std::nullopt;
  }
  return any_live ? "every live robot completed its sequence" : "every robot is lost";
}

LockstepResult Lockstep::Impl::run() {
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
    truth.publish_local(world, {SnapshotKind::kStep, state.newly_done, state.newly_failed, ""});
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
  truth.publish_local(world, {SnapshotKind::kFinal, state.newly_done, state.newly_failed, reason});
  LockstepResult result;
  result.steps = world.step();
  result.end_reason = reason;
  result.wall_time_s = seconds_since(start);
  result.holds = state.holds;
  for (const Body& body : world.bodies()) {
    if (body.lost) result.lost_robots.push_back(body.id);
  }
  truth.wait_for_acks(kFinalAckTimeoutS);
  return result;
}

Lockstep::Lockstep(const dds::Participant& participant, const Scenario& scenario, World& world,
                   TrajectoryLog& log, const LockstepParams& params, StepHook before_truth,
                   Checkpointing checkpointing)
    : impl_(std::make_unique<Impl>(participant, scenario, world, log, params,
                                   std::move(before_truth), std::move(checkpointing))) {}

Lockstep::~Lockstep() = default;

LockstepResult Lockstep::run() { return impl_->run(); }

}  // namespace tcf::sim
