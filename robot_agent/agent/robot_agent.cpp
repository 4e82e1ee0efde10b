#include "robot_agent/agent/robot_agent.hpp"

#include <chrono>

#include "common/core/error.hpp"
#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/shutdown.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/topic_names.hpp"
#include "common/dds/waitset.hpp"
#include "robot_agent/agent/poi_observer.hpp"
#include "robot_agent/agent/pose_reporter.hpp"
#include "robot_agent/agent/robot_usage.hpp"
#include "robot_agent/agent/rvo_planner.hpp"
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
        manager(participant, robot.id, robot.type, params, robot.start, tasks),
        planner(robot.type, params, config.planner, config.time_horizon_s),
        velocity(participant, robot.id, robot.type, params),
        waitset(participant) {
    waitset.attach(reporter.data_available());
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

  // Answers one snapshot; false when the agent must stop with a failure.
  bool answer(const Observation& obs) {
    tasks.poll();  // sequences that arrive mid-mission are checked (and logged) at once
    if (obs.plan_id != plan_id) {
      if (!tasks.wait_for_plan(obs.plan_id, config.plan_timeout_s)) {
        log::error("no task sequence for plan {} within {} s", obs.plan_id, config.plan_timeout_s);
        return false;
      }
      if (plan_id == 0) {
        manager.start_plan(obs);
      } else {
        manager.switch_plan(obs);
      }
      plan_id = obs.plan_id;
    }
    // The frame of step k is processed before step k is answered (lockstep).
    if (obs.camera_frame && observer) {
      observer->process(obs, std::chrono::duration<double>(config.frame_timeout_s));
    }
    usage.update(obs.self.position_m);
    manager.update(obs, usage);
    const std::optional<motion::Waypoint> target = manager.target();
    const Eigen::Vector2d v_opt = planner.compute(obs, target);
    const motion::ControlInput input =
        velocity.to_input(obs, v_opt, target, planner.control_input());
    const Progress& progress = manager.progress();
    reporter.publish_state(obs, {usage.usage_m(), manager.available(), progress.task_id,
                                 static_cast<int>(progress.done_tasks.size())});
    velocity.publish(obs.step, plan_id, input, progress, usage.usage_m(),
                     observer ? observer->revision() : 0);
    return true;
  }

  int run() {
    announce();
    using Clock = std::chrono::steady_clock;
    auto last_truth = Clock::now();
    long long last_step = -1;
    for (;;) {
      if (dds::stop_requested()) {
        log::info("stopped by a signal");
        return 0;
      }
      std::optional<Observation> obs = reporter.poll(last_step);
      if (!obs) {
        const auto idle = std::chrono::duration<double>(Clock::now() - last_truth).count();
        if (idle >= config.idle_timeout_s) {
          log::error("no truth snapshot for {} s: giving up", config.idle_timeout_s);
          return 1;
        }
        waitset.wait(std::chrono::duration<double>(config.idle_timeout_s - idle));
        continue;
      }
      last_truth = Clock::now();
      if (obs->finished) {
        log::info("sim stopped at step {}: {}; usage {:.3f} m, {} tasks done, {} camera frames",
                  obs->step, obs->end_reason, usage.usage_m(), manager.progress().done_tasks.size(),
                  observer ? observer->frames() : 0);
        return 0;
      }
      if (obs->self_lost) {
        log::error("the sim reports this robot lost at step {}", obs->step);
        return 1;
      }
      if (!answer(*obs)) return 1;
      last_step = obs->step;
    }
  }

  AgentConfig config;
  Robot robot;
  RobotTypeParams params;
  dds::Topic<tcf_msg_RobotAnnounce> announce_topic;
  dds::Writer<tcf_msg_RobotAnnounce> announce_writer;
  PoseReporter reporter;
  TaskListSubscriber tasks;
  StatusTaskManager manager;
  RvoPlanner planner;
  VelocityPublisher velocity;
  RobotUsage usage;
  dds::WaitSet waitset;
  std::unique_ptr<PoiObserver> observer;  // UAVs with a camera
  int plan_id = 0;
};

RobotAgent::RobotAgent(const dds::Participant& participant, const Scenario& scenario,
                       const AgentConfig& config)
    : impl_(std::make_unique<Impl>(participant, scenario, config)) {}

RobotAgent::~RobotAgent() = default;

int RobotAgent::run() { return impl_->run(); }

}  // namespace tcf::agent
