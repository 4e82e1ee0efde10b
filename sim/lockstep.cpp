#include "sim/lockstep.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/shutdown.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/topic_names.hpp"
#include "common/dds/waitset.hpp"
#include "sim/command_inbox.hpp"
#include "sim/truth_publisher.hpp"

namespace tcf::sim {

using Clock = std::chrono::steady_clock;

struct Lockstep::Impl {
  Impl(const dds::Participant& participant, const Scenario& scenario, World& world,
       TrajectoryLog& log, const LockstepParams& params, StepHook hook)
      : world(world),
        log(log),
        params(params),
        hook(std::move(hook)),
        inbox(participant, scenario),
        truth(participant),
        mission_topic(participant, topics::kMissionStatus),
        mission_reader(participant, mission_topic, dds::qos::latched()),
        waitset(participant),
        reports(world.bodies().size()) {
    for (const dds_entity_t c : inbox.conditions()) waitset.attach(c);
    waitset.attach(mission_reader.data_available());
  }

  // Reads mission/status: remembers the running plan, returns an end reason when the
  // coordinator ended the mission of plan_id.
  std::optional<std::string> poll_mission() {
    std::optional<std::string> ended;
    mission_reader.take_each([&](const tcf_msg_MissionStatus& msg) {
      if (msg.state == tcf_msg_MISSION_RUNNING && plan_id == 0 && msg.plan_id > 0) {
        plan_id = msg.plan_id;
      }
      if (plan_id != 0 && msg.plan_id == plan_id &&
          (msg.state == tcf_msg_MISSION_FINISHED || msg.state == tcf_msg_MISSION_ABORTED)) {
        ended = "coordinator ended the mission: " + dds::text(msg.reason);
      }
    });
    return ended;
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
    log::info("mission plan {} running: stepping with dt = {} s", plan_id, world.dt_s());
  }

  // Waits until every live robot answered step k; marks the silent ones lost. Returns an
  // end reason when the mission ended or a stop was requested meanwhile.
  std::optional<std::string> gather(long long k, double timeout_s) {
    inbox.clear();
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
      inbox.collect(k, plan_id);
      if (auto ended = poll_mission()) return ended;
      bool pending = false;
      for (std::size_t i = 0; i < world.bodies().size(); ++i) {
        if (!world.bodies()[i].lost && !inbox.answer(static_cast<int>(i))) pending = true;
      }
      if (!pending) return std::nullopt;
      if (dds::stop_requested()) return "interrupted by a stop signal";
      if (Clock::now() >= deadline) break;
      waitset.wait(deadline - Clock::now());
    }
    for (std::size_t i = 0; i < world.bodies().size(); ++i) {
      const Body& body = world.bodies()[i];
      if (body.lost || inbox.answer(static_cast<int>(i))) continue;
      log::error("robot {} did not answer step {} within {} s: reported lost, held still", body.id,
                 k, timeout_s);
      world.set_lost(static_cast<int>(i));
      reports[i].phase = tcf_msg_PHASE_IDLE;
    }
    return std::nullopt;
  }

  // Applies the answers of step k: reports, done set, log line, inputs for the step.
  std::vector<motion::ControlInput> apply_answers() {
    const std::size_t n = world.bodies().size();
    std::vector<motion::ControlInput> inputs(n);
    std::vector<std::vector<int>> done_now(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& answer = inbox.answer(static_cast<int>(i));
      if (!answer || world.bodies()[i].lost) continue;
      inputs[i] = answer->input;
      reports[i] = {answer->task_id, answer->phase, answer->usage_m, answer->sequence_complete};
      for (const int id : answer->done_tasks) {
        if (!std::binary_search(done.begin(), done.end(), id)) done_now[i].push_back(id);
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      for (const int id : done_now[i]) {
        if (!std::binary_search(done.begin(), done.end(), id)) {
          done.insert(std::upper_bound(done.begin(), done.end(), id), id);
        }
      }
    }
    log.write_step(world, log_reports(done_now));
    return inputs;
  }

  std::vector<AgentReport> log_reports(std::vector<std::vector<int>> done_now = {}) const {
    std::vector<AgentReport> out;
    for (std::size_t i = 0; i < reports.size(); ++i) {
      AgentReport report{reports[i].task_id, phase_name(reports[i].phase), {}};
      if (i < done_now.size()) report.done_now = std::move(done_now[i]);
      out.push_back(std::move(report));
    }
    return out;
  }

  std::optional<std::string> finished_reason() const {
    bool any_live = false;
    for (std::size_t i = 0; i < reports.size(); ++i) {
      if (world.bodies()[i].lost) continue;
      any_live = true;
      if (!reports[i].sequence_complete) return std::nullopt;
    }
    return any_live ? "every live robot completed its sequence" : "every robot is lost";
  }

  LockstepResult run() {
    wait_for_start();
    const auto start = Clock::now();
    std::string reason;
    if (ended_before_start) reason = *ended_before_start;
    while (!ended_before_start) {
      const long long k = world.step();
      const std::vector<bool> frames = hook ? hook(world) : std::vector<bool>();
      truth.publish(world, plan_id, reports, done, frames, false, "");
      const double timeout = k == 0 ? params.start_timeout_s : params.step_timeout_s;
      if (auto ended = gather(k, timeout)) {
        reason = *ended;
        break;
      }
      std::vector<motion::ControlInput> inputs = apply_answers();
      if (auto finished = finished_reason()) {
        reason = *finished;
        break;
      }
      if (k + 1 > params.max_steps) {
        reason = fmt::format("reached max steps {}", params.max_steps);
        break;
      }
      world.advance(inputs);
    }
    // The log is complete on disk before anyone learns that the mission ended.
    log.write_end(world, log_reports(), reason);
    truth.publish(world, plan_id, reports, done, {}, true, reason);
    LockstepResult result;
    result.steps = world.step();
    result.end_reason = reason;
    result.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
    for (const Body& body : world.bodies()) {
      if (body.lost) result.lost_robots.push_back(body.id);
    }
    truth.wait_for_acks(3.0);
    return result;
  }

  World& world;
  TrajectoryLog& log;
  LockstepParams params;
  StepHook hook;
  CommandInbox inbox;
  TruthPublisher truth;
  dds::Topic<tcf_msg_MissionStatus> mission_topic;
  dds::Reader<tcf_msg_MissionStatus> mission_reader;
  dds::WaitSet waitset;
  std::vector<RobotReport> reports;  // per body index
  std::vector<int> done;             // sorted task ids reported done
  int plan_id = 0;
  std::optional<std::string> ended_before_start;  // the mission ended as it started
};

Lockstep::Lockstep(const dds::Participant& participant, const Scenario& scenario, World& world,
                   TrajectoryLog& log, const LockstepParams& params, StepHook before_truth)
    : impl_(std::make_unique<Impl>(participant, scenario, world, log, params,
                                   std::move(before_truth))) {}

Lockstep::~Lockstep() = default;

LockstepResult Lockstep::run() { return impl_->run(); }

}  // namespace tcf::sim
