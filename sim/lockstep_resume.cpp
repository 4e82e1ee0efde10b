// The lockstep's checkpoint state: what it saves each step and a resumed sim restores
// (sim/lockstep_impl.hpp, docs/online.md "A sim that dies").
#include <algorithm>
#include <thread>

#include "common/dds/log.hpp"
#include "common/dds/shutdown.hpp"
#include "sim/lockstep_impl.hpp"

namespace tcf::sim {

// The lockstep's part of a checkpoint, in `saved` (reused from step to step).
const LockstepState& Lockstep::Impl::capture(bool finished, const std::string& end_reason) {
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

void Lockstep::Impl::restore(const LockstepState& s) {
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
void Lockstep::Impl::wait_for_hosts(const std::vector<int>& ids) {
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

}  // namespace tcf::sim
