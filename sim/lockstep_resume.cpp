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
  saved = state;
  saved.finished = finished;
  saved.end_reason = end_reason;
  return saved;
}

void Lockstep::Impl::restore(const LockstepState& s) {
  state = s;
  state.finished = false;
  state.end_reason.clear();
  inbox.add_task_ids(state.added_task_ids);
  // The latched sim/control sample is read at the step's hold check, as it was: its hold
  // request counts only when it is not last_hold_request's.
  wait_for_hosts(state.host_ids);
  log::info("resumed at step {} (plan {}): {} tasks done, {} holds so far", world.step(),
            state.plan_id, state.done.size(), state.holds);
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
