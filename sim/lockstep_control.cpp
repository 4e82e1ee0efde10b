// The lockstep's mission, sim/control, holds and agent hosts (sim/lockstep_impl.hpp).
#include <algorithm>
#include <filesystem>
#include <thread>

#include "common/dds/log.hpp"
#include "common/dds/sample_check.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/shutdown.hpp"
#include "sim/lockstep_impl.hpp"

namespace tcf::sim {

// Reads mission/status: remembers the running plan, returns an end reason when the
// coordinator ended the mission of plan_id.
std::optional<std::string> Lockstep::Impl::poll_mission() {
  std::optional<std::string> ended;
  mission_reader.take_each([&](const tcf_msg_MissionStatus& msg) {
    if (auto reason = dds::check_sample(msg)) {
      log::error("rejected mission/status: {}", *reason);
      return;
    }
    if (msg.state == tcf_msg_MISSION_RUNNING && state.plan_id == 0 && msg.plan_id > 0) {
      state.plan_id = msg.plan_id;
    }
    if (state.plan_id != 0 && msg.plan_id >= state.plan_id &&
        (msg.state == tcf_msg_MISSION_FINISHED || msg.state == tcf_msg_MISSION_ABORTED)) {
      ended = "coordinator ended the mission: " + dds::text(msg.reason);
    }
  });
  return ended;
}

void Lockstep::Impl::mark_lost(int robot_id, const char* why) {
  for (std::size_t i = 0; i < world.bodies().size(); ++i) {
    if (world.bodies()[i].id != robot_id || world.bodies()[i].lost) continue;
    log::error("robot {} lost at step {}: {}", robot_id, world.step(), why);
    world.set_lost(static_cast<int>(i));
    state.reports[i].phase = tcf_msg_PHASE_IDLE;
    state.replan_due = true;
  }
}

// Takes sim/control: robots the coordinator found lost, a new hold request.
void Lockstep::Impl::poll_control() {
  if (!control.poll()) return;
  const ControlState& c = *control.state();
  for (const int id : c.lost_robots) mark_lost(id, "its fleet/state liveliness ended");
  if (c.hold_request != state.last_hold_request) {
    state.last_hold_request = c.hold_request;
    state.hold_requested = true;
  }
}

// Only delays the first step: what happens at each step does not change.
void Lockstep::Impl::wait_for_gate() const {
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

void Lockstep::Impl::wait_for_start() {
  const auto deadline = Clock::now() + std::chrono::duration<double>(params.start_timeout_s);
  while (state.plan_id == 0) {
    // RUNNING and ABORTED may come in one batch: keep the end, or the sim would run a
    // mission its coordinator has already given up.
    ended_before_start = poll_mission();
    if (state.plan_id != 0) break;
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
  if (control.poll()) state.last_hold_request = control.state()->hold_request;
  log::info("mission plan {} running: stepping with dt = {} s", state.plan_id, world.dt_s());
}

bool Lockstep::Impl::new_estimates() const {
  for (std::size_t i = 0; i < state.reports.size(); ++i) {
    if (state.reports[i].poi_revision != state.revisions_at_hold[i]) return true;
  }
  return false;
}

// Does step k need a hold? Applies the faults scripted for k first.
bool Lockstep::Impl::hold_due(long long k) {
  for (const int id : params.holds.failures(k)) mark_lost(id, "fault injected");
  poll_control();
  return state.replan_due || state.hold_requested || params.holds.events_at.contains(k) ||
         params.holds.poi_due(k, state.last_hold_step, new_estimates());
}

// The sim/truth snapshot of this step, without camera frames.
SnapshotContent Lockstep::Impl::snapshot(SnapshotKind kind) const {
  SnapshotContent content;
  content.kind = kind;
  content.plan_id = state.plan_id;
  content.reports = state.reports;
  content.done_tasks = state.done;
  return content;
}

// Publishes the hold of step k and waits for the coordinator's release. Returns an end
// reason when the mission ended or a stop was requested meanwhile.
std::optional<std::string> Lockstep::Impl::hold(long long k) {
  truth.publish(world, snapshot(SnapshotKind::kHold));
  const auto deadline = Clock::now() + std::chrono::duration<double>(params.hold_timeout_s);
  bool asked_again = false;  // a hold request the release does not answer
  for (;;) {
    poll_control();
    if (auto ended = poll_mission()) return ended;
    const auto& c = control.state();
    if (c && c->release_step == k && c->plan_id >= state.plan_id) {
      if (c->plan_id != state.plan_id)
        log::info("step {}: plan {} -> {}", k, state.plan_id, c->plan_id);
      state.plan_id = c->plan_id;
      inbox.add_task_ids(c->added_tasks);
      for (const int id : c->added_tasks) {
        auto& ids = state.added_task_ids;  // ascending, each once
        const auto at = std::lower_bound(ids.begin(), ids.end(), id);
        if (at == ids.end() || *at != id) ids.insert(at, id);
      }
      // A request the coordinator took after this hold's re-plan asked for a hold that
      // may have come in the same sample as the release: it is the next step's hold.
      asked_again = c->hold_request != c->released_hold_request;
      break;
    }
    if (dds::stop_requested()) return "interrupted by a stop signal";
    if (Clock::now() >= deadline) {
      log::error("no answer to the hold at step {} within {} s: going on with plan {}", k,
                 params.hold_timeout_s, state.plan_id);
      break;
    }
    waitset.wait(deadline - Clock::now());
  }
  state.replan_due = false;
  state.hold_requested = asked_again;
  state.last_hold_step = k;
  for (std::size_t i = 0; i < state.reports.size(); ++i)
    state.revisions_at_hold[i] = state.reports[i].poi_revision;
  ++state.holds;
  return std::nullopt;
}

// Agent processes that said hello since the last step get their robots' truth and
// commands batched from this step on (the same contents: the trajectory does not change).
void Lockstep::Impl::poll_hosts() {
  lost_flags.resize(world.bodies().size());
  for (std::size_t i = 0; i < lost_flags.size(); ++i) lost_flags[i] = world.bodies()[i].lost;
  for (const AgentHost& host : hosts.poll(lost_flags)) {
    truth.add_host(participant, host);
    state.host_ids.push_back(host.host_id);
  }
}

}  // namespace tcf::sim
