#include "robot_agent/agent/robot_agent.hpp"

#include <chrono>

#include "common/core/clock.hpp"
#include "common/core/error.hpp"
#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/topic_names.hpp"
#include "common/environment/path_planner.hpp"
#include "common/environment/robot_class.hpp"
#include "robot_agent/agent/agent_journal.hpp"
#include "robot_agent/agent/avoidance_planner.hpp"
#include "robot_agent/agent/path_publisher.hpp"
#include "robot_agent/agent/poi_observer.hpp"
#include "robot_agent/agent/pose_reporter.hpp"
#include "robot_agent/agent/robot_usage.hpp"
#include "robot_agent/agent/status_task_manager.hpp"
#include "robot_agent/agent/task_list_subscriber.hpp"
#include "robot_agent/agent/velocity_publisher.hpp"

namespace tcf::agent {
namespace {
const Robot& find_robot(const Scenario& scenario, int robot_id) {
  const int index = scenario.robot_index(robot_id);
  if (index < 0) {
    throw InputError(
        fmt::format("{}: --id: robot {} is not in the scenario", scenario.source_path, robot_id));
  }
  return scenario.robots[static_cast<std::size_t>(index)];
}

// The global planner of the robot's class, built once; none when nothing in the
// environment stops the robot, so open-world missions run exactly as before. Aerial robots
// plan at their type's cruise_height_m, the height the coordinator's path costs assume
// (robot_class's default): UAVs climb to a task's height along the travel leg.
std::unique_ptr<const environment::PathPlanner> make_global_planner(const Scenario& scenario,
                                                                    RobotType type) {
  if (scenario.environment.empty()) return nullptr;
  const environment::RobotClass robot_class = environment::robot_class(scenario, type);
  environment::ObstacleSet obstacles(scenario.environment, robot_class);
  if (obstacles.empty()) return nullptr;
  return std::make_unique<const environment::PathPlanner>(std::move(obstacles));
}

std::vector<geometry::Polygon> blocking_polygons(const environment::PathPlanner* planner) {
  return planner ? planner->obstacles().polygons() : std::vector<geometry::Polygon>{};
}
}  // namespace

struct RobotAgent::Impl {
  Impl(const dds::Participant& participant, const Scenario& scenario, const AgentConfig& config)
      : config(config),
        robot(find_robot(scenario, config.robot_id)),
        params(scenario.params(robot.type)),
        announce_topic(participant, topics::kAnnounce),
        announce_writer(participant, announce_topic, dds::qos::latched()),
        reporter(participant, robot.id),
        tasks(participant, robot.id),
        global_planner(make_global_planner(scenario, robot.type)),
        manager(participant, robot.id, robot.type, params, robot.start, tasks,
                global_planner.get()),
        planner(robot.type, params, config.planner, config.time_horizon_s,
                blocking_polygons(global_planner.get())),
        velocity(participant, robot.id, robot.type, params) {
    manager.set_planning_radius_m(planner.planning_radius_m());
    // Only robots that plan around obstacles have a path worth drawing (an open-world leg
    // is the straight line the dashboard's route already shows).
    if (global_planner) paths = std::make_unique<PathPublisher>(participant, robot.id);
    if (params.camera) {
      observer = std::make_unique<PoiObserver>(participant, robot.id, *params.camera, scenario.pois,
                                               scenario.sensing, config.pose_noise,
                                               config.pose_noise_seed);
    }
  }

  void announce() {
    tcf_msg_RobotAnnounce msg{};
    msg.robot_id = robot.id;
    msg.type = const_cast<char*>(to_string(robot.type));  // static string, only read
    msg.start.x = robot.start.x();
    msg.start.y = robot.start.y();
    msg.start.z = robot.start.z();
    msg.start.yaw = robot.start_yaw_rad;
    msg.capacity_m = robot.capacity;
    announce_writer.write(msg);
    log::info("announced robot {} ({})", robot.id, to_string(robot.type));
  }

  // The sequence of the plan `obs` names becomes the current one: from the journal when
  // `replayed`, else as it arrives. False when it does not come in time.
  bool adopt_plan(const Observation& obs, const JournalRecord* replayed) {
    if (replayed) {
      if (!replayed->adopted || replayed->adopted->plan_id != obs.plan_id) {
        throw InputError(fmt::format("{}: robot {} step {}: plan {} begins without its sequence",
                                     journal->path(), robot.id, obs.step, obs.plan_id));
      }
      tasks.adopt(*replayed->adopted);
    } else if (!tasks.wait_for_plan(obs.plan_id, config.plan_timeout_s)) {
      log::error("r{}: no task sequence for plan {} within {} s", robot.id, obs.plan_id,
                 config.plan_timeout_s);
      return false;
    }
    return true;
  }

  // Answers one snapshot; false when the agent must stop with a failure. `replayed`: the
  // journaled step it replays (nothing waited for; its task statuses and POI samples go out
  // again, rebuilding this process's writers' history, which the coordinator takes
  // idempotently; command, state and path are kept for after the replay), nullptr for a
  // live step, which is journaled before its answer goes out.
  bool answer(const Observation& obs, const JournalRecord* replayed = nullptr) {
    const TaskSequence* adopted = nullptr;
    if (!replayed) tasks.poll();  // sequences that arrive mid-mission are checked at once
    if (obs.plan_id != plan_id) {
      if (!adopt_plan(obs, replayed)) return false;
      adopted = &*tasks.sequence();
      if (plan_id == 0) {
        manager.start_plan(obs);
      } else {
        manager.switch_plan(obs);
      }
      plan_id = obs.plan_id;
    }
    // The frame of step k is processed before step k is answered (lockstep).
    bool frame_processed = false;
    seen.clear();
    if (obs.camera_frame && observer) {
      if (!replayed) {
        frame_processed =
            observer->process(obs, std::chrono::duration<double>(config.frame_timeout_s), &seen);
      } else if (replayed->frame_processed) {
        observer->replay(obs, replayed->seen);
        if (observer->revision() != replayed->poi_revision) {
          throw InputError(fmt::format(
              "{}: robot {} step {}: POI revision {} where the journal has {} (a journal of "
              "another scenario or sensing?)",
              journal->path(), robot.id, obs.step, observer->revision(), replayed->poi_revision));
        }
      }
    }
    usage.update(obs.self.position_m);
    manager.update(obs, usage);
    if (paths) paths->update(obs.step, plan_id, manager.progress().task_id, manager.route());
    const std::optional<motion::Waypoint> target = manager.target();
    const Eigen::Vector2d v_opt = planner.compute(obs, target, manager.available());
    const motion::ControlInput input =
        velocity.to_input(obs, v_opt, target, planner.control_input());
    const Progress& progress = manager.progress();
    state = {usage.usage_m(), manager.available(), progress.task_id,
             static_cast<int>(progress.done_tasks.size()), progress.no_progress_events};
    const int revision = observer ? observer->revision() : 0;
    if (replayed) {
      velocity.compose(obs.step, plan_id, input, progress, usage.usage_m(), revision);
      return true;
    }
    reporter.publish_state(obs, state);
    if (journal) journal->add(robot.id, obs, adopted, frame_processed, seen, revision);
    if (batch) {
      batch->push_back(
          velocity.compose(obs.step, plan_id, input, progress, usage.usage_m(), revision));
    } else {
      if (journal) journal->flush();  // journaled before the answer leaves
      velocity.publish(obs.step, plan_id, input, progress, usage.usage_m(), revision);
    }
    return true;
  }

  // Replays one journaled step (they come in order, from step 0 on).
  void replay(const JournalRecord& record) {
    if (record.observation.step != last_step + 1) {
      throw InputError(fmt::format("{}: robot {}: step {} follows step {}", journal->path(),
                                   robot.id, record.observation.step, last_step));
    }
    if (paths) paths->set_muted(true);
    answer(reporter.restore(record.observation), &record);
    last_step = record.observation.step;
  }

  // After the replay: the robot's state and path go out again (from this process's new
  // writers), and with `publish_command` its answer to the last step replayed.
  void finish_replay(bool publish_command) {
    if (paths) paths->set_muted(false);
    if (last_step < 0) return;
    reporter.publish_state(reporter.observation(), state);
    if (publish_command) velocity.publish_composed();
    log::info("r{}: resumed from the journal at step {}: plan {}, task {}, {} tasks done", robot.id,
              last_step, plan_id, manager.progress().task_id, manager.progress().done_tasks.size());
  }

  AgentStatus poll() { return handle(reporter.poll(last_step)); }

  AgentStatus answer_batched(const tcf_msg_LocalTruth& msg, const std::string& topic,
                             std::vector<tcf_msg_VelocityCommand>* commands) {
    const Observation* obs = reporter.offer(msg, last_step, topic);
    if (!obs) return AgentStatus::kRunning;  // dropped or rejected: as if it had not come
    batch = commands;
    const AgentStatus status = handle(obs);
    batch = nullptr;
    return status;
  }

  // Answers `obs` (nullptr: nothing came; checks the idle timeout).
  AgentStatus handle(const Observation* obs) {
    using Clock = std::chrono::steady_clock;
    if (!obs) {
      const auto idle = seconds_since(last_truth);
      if (idle < config.idle_timeout_s) return AgentStatus::kRunning;
      log::error("r{}: no truth snapshot for {} s: giving up", robot.id, config.idle_timeout_s);
      return AgentStatus::kFailed;
    }
    last_truth = Clock::now();
    if (obs->finished) {
      log::info(
          "r{}: sim stopped at step {}: {}; usage {:.3f} m, {} tasks done, {} camera frames, "
          "{} no-progress events",
          robot.id, obs->step, obs->end_reason, usage.usage_m(),
          manager.progress().done_tasks.size(), observer ? observer->frames() : 0,
          manager.progress().no_progress_events);
      return AgentStatus::kFinished;
    }
    if (obs->self_lost) {
      log::error("r{}: the sim reports this robot lost at step {}", robot.id, obs->step);
      return AgentStatus::kFailed;
    }
    if (!answer(*obs)) return AgentStatus::kFailed;
    last_step = obs->step;
    return AgentStatus::kRunning;
  }

  AgentConfig config;
  Robot robot;
  RobotTypeParams params;
  dds::Topic<tcf_msg_RobotAnnounce> announce_topic;
  dds::Writer<tcf_msg_RobotAnnounce> announce_writer;
  PoseReporter reporter;
  TaskListSubscriber tasks;
  std::unique_ptr<const environment::PathPlanner> global_planner;  // nullptr: open world
  StatusTaskManager manager;
  AvoidancePlanner planner;
  VelocityPublisher velocity;
  RobotUsage usage;
  std::unique_ptr<PoiObserver> observer;  // UAVs with a camera
  std::unique_ptr<PathPublisher> paths;   // fleet/path, with a global planner
  int plan_id = 0;
  long long last_step = -1;
  AgentJournal* journal = nullptr;               // the process's, or none
  std::vector<perception::RawObservation> seen;  // this step's raw tag estimates, reused
  StateReport state;                             // as of the last step answered
  // While answering an agent host's batch: where the command goes instead of r<i>/cmd_vel.
  std::vector<tcf_msg_VelocityCommand>* batch = nullptr;
  std::chrono::steady_clock::time_point last_truth = std::chrono::steady_clock::now();
};

RobotAgent::RobotAgent(const dds::Participant& participant, const Scenario& scenario,
                       const AgentConfig& config)
    : impl_(std::make_unique<Impl>(participant, scenario, config)) {}

RobotAgent::~RobotAgent() = default;

int RobotAgent::robot_id() const { return impl_->robot.id; }
void RobotAgent::announce() {
  impl_->announce();
  impl_->last_truth = std::chrono::steady_clock::now();
}
dds_entity_t RobotAgent::truth_reader() const { return impl_->reporter.truth_reader(); }
AgentStatus RobotAgent::poll() { return impl_->poll(); }
void RobotAgent::set_journal(AgentJournal* journal) { impl_->journal = journal; }
void RobotAgent::replay(const JournalRecord& record) { impl_->replay(record); }
void RobotAgent::finish_replay(bool publish_command) { impl_->finish_replay(publish_command); }
long long RobotAgent::last_step() const { return impl_->last_step; }
const tcf_msg_VelocityCommand& RobotAgent::last_command() const {
  return impl_->velocity.composed();
}
AgentStatus RobotAgent::answer_batched(const tcf_msg_LocalTruth& msg, const std::string& topic,
                                       std::vector<tcf_msg_VelocityCommand>* commands) {
  return impl_->answer_batched(msg, topic, commands);
}

}  // namespace tcf::agent
