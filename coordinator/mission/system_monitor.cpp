#include "coordinator/mission/system_monitor.hpp"

#include <algorithm>
#include <cmath>

#include "common/dds/log.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/topic_names.hpp"
#include "coordinator/mission/fleet_sample_check.hpp"
#include "coordinator/mission/poi_sample_check.hpp"

namespace tcf::mission {
SystemMonitor::SystemMonitor(const dds::Participant& participant, const Scenario& scenario)
    : scenario_(scenario),
      announce_topic_(participant, topics::kAnnounce),
      announce_reader_(participant, announce_topic_, dds::qos::latched()),
      state_topic_(participant, topics::kState),
      state_reader_(participant, state_topic_, dds::qos::state()),
      status_topic_(participant, topics::kTaskStatus),
      status_reader_(participant, status_topic_, dds::qos::latched()),
      truth_topic_(participant, topics::kTruth),
      truth_reader_(participant, truth_topic_, dds::qos::lockstep()),
      poi_topic_(participant, topics::kPoiEstimates),
      poi_reader_(participant, poi_topic_, dds::qos::latched()),
      detection_topic_(participant, topics::kPoiDetections),
      detection_reader_(participant, detection_topic_, dds::qos::latched_keep_all()) {}

std::vector<dds_entity_t> SystemMonitor::conditions() const {
  return {announce_reader_.data_available(), state_reader_.data_available(),
          status_reader_.data_available(),   truth_reader_.data_available(),
          poi_reader_.data_available(),      detection_reader_.data_available()};
}

void SystemMonitor::poll(MissionTracker* tracker) {
  take_announces();
  take_states();
  take_statuses(tracker);
  take_truth(tracker);
  take_poi_estimates();
  take_poi_detections();
}

void SystemMonitor::take_poi_detections() {
  detection_reader_.take_each([&](const tcf_msg_PoiDetections& msg) {
    auto checked = check_poi_detections(msg, scenario_);
    if (const std::string* reason = rejection(checked)) {
      log::error("rejected poi/detections: {}", *reason);
      return;
    }
    // One sample per robot and frame: a restarted agent may send a frame's again (it
    // answers that step anew, or rebuilds its writer's history from its journal).
    pois_.add_frame(msg.robot_id, msg.step, std::get<0>(checked));
  });
}

void SystemMonitor::take_poi_estimates() {
  poi_reader_.take_each([&](const tcf_msg_PoiEstimate& msg) {
    auto checked = check_poi_estimate(msg, scenario_);
    if (const std::string* reason = rejection(checked)) {
      log::error("rejected poi/estimates: {}", *reason);
      return;
    }
    // The newest revision of each robot's estimate of a tag wins, also over an older one a
    // restarted agent sends again.
    pois_.add_estimate(msg.robot_id, static_cast<int>(msg.revision), std::get<0>(checked));
  });
}

void SystemMonitor::take_announces() {
  announce_reader_.take_each([&](const tcf_msg_RobotAnnounce& msg) {
    if (auto reason = check_announce(msg, scenario_)) {
      log::error("rejected fleet/announce: {}", *reason);
      return;
    }
    if (announced_.insert(msg.robot_id).second) {
      log::info("robot {} ({}) announced", msg.robot_id, dds::text(msg.type));
    }
  });
}

void SystemMonitor::take_states() {
  const auto lost = [&](const tcf_msg_RobotState& key) {
    if (scenario_.robot_index(key.robot_id) >= 0) liveliness_lost_.insert(key.robot_id);
  };
  state_reader_.take_each_noting_lost(
      [&](const tcf_msg_RobotState& msg) {
        if (auto reason = check_state(msg, scenario_)) {
          log::error("rejected fleet/state of robot {}: {}", msg.robot_id, *reason);
          return;
        }
        RobotView& view = robots_[msg.robot_id];
        view.step = msg.step;
        view.position_m = Eigen::Vector3d(msg.pose.x, msg.pose.y, msg.pose.z);
        view.usage_m = msg.usage_m;
        view.available = msg.available;
        view.current_task = msg.current_task;
        view.no_progress_events = msg.no_progress_events;
        liveliness_lost_.erase(msg.robot_id);  // a state again: alive (e.g. a restarted agent)
      },
      lost);
}

void SystemMonitor::take_statuses(MissionTracker* tracker) {
  status_reader_.take_each([&](const tcf_msg_TaskStatus& msg) {
    const auto phase = check_status(msg, scenario_);
    if (const std::string* reason = rejection(phase)) {
      log::error("rejected mission/task_status: {}", *reason);
      return;
    }
    if (tracker == nullptr) return;
    if (auto reason =
            tracker->on_status(msg.task_id, msg.robot_id, msg.plan_id, std::get<TaskPhase>(phase),
                               msg.start_step, msg.finish_step)) {
      log::error("rejected mission/task_status from robot {}: {}", msg.robot_id, *reason);
    }
  });
}

void SystemMonitor::take_truth(MissionTracker* tracker) {
  truth_reader_.take_each([&](const tcf_msg_TruthSnapshot& msg) {
    if (msg.plan_id <= 0) return;  // no mission yet
    // Per step the coordinator follows the step, the hold, the end, the lost set and the
    // done set: O(1) plus what changed. The robots' entries are read where it uses them, at
    // a hold (the re-plan) and at the end (the report); between, fleet/state has them.
    // Its step-level numbers and lost ids are always checked; its robot entries only when
    // they are read, its done list only when the tracker reads it (a new length).
    const bool with_robots = msg.hold || msg.finished;
    const bool new_done = msg.done_tasks._length != done_seen_;
    if (auto reason = check_truth(msg, scenario_, {with_robots, with_robots || new_done})) {
      log::error("rejected sim/truth step {}: {}", msg.step, *reason);
      return;
    }
    // The done set only grows: a snapshot whose list is as long as the last one the tracker
    // took whole adds nothing, so most steps cost O(1) here instead of O(done tasks). A list
    // with a rejected id is taken again with the next snapshot.
    if (tracker != nullptr && new_done) {
      bool all_taken = true;
      for (const int32_t id : dds::view(msg.done_tasks)) {
        if (auto reason = tracker->on_done(id)) {
          log::error("rejected done task in sim/truth step {}: {}", msg.step, *reason);
          all_taken = false;
        }
      }
      if (all_taken) done_seen_ = msg.done_tasks._length;
    }
    // Keep the newest; the last snapshot wins over anything older, and at one step the
    // real snapshot wins over its hold.
    if (truth_ && msg.step == truth_->step && msg.hold && !truth_->hold) return;
    if (truth_ && !(msg.step >= truth_->step || msg.finished)) return;
    if (truth_ && truth_->finished && !msg.finished) return;
    update_truth(msg, with_robots);
  });
}

void SystemMonitor::update_truth(const tcf_msg_TruthSnapshot& msg, bool with_robots) {
  TruthView& view = truth_ ? *truth_ : truth_.emplace();
  view.step = msg.step;
  view.plan_id = msg.plan_id;
  view.hold = msg.hold;
  view.time_s = msg.time_s;
  view.dt_s = msg.dt_s;
  view.min_separation_m = msg.min_separation_m;
  view.min_clearance_m = msg.min_clearance_m;
  view.min_obstacle_clearance_m = msg.min_obstacle_clearance_m;
  view.finished = msg.finished;
  if (msg.finished) view.end_reason = dds::text(msg.end_reason);
  // Robots are never found again once lost: the same length is the same set.
  if (msg.lost_robots._length != view.lost.size()) {
    view.lost.clear();
    for (const int32_t id : dds::view(msg.lost_robots)) view.lost.insert(id);
  }
  if (!with_robots) return;
  for (const tcf_msg_RobotTruth& r : dds::view(msg.robots)) {
    RobotTruthView& robot = view.robots[r.robot_id];  // after the first time: no allocation
    robot.position_m = Eigen::Vector3d(r.pose.x, r.pose.y, r.pose.z);
    robot.task_id = r.task_id;
    robot.phase = static_cast<AgentPhase>(r.phase);  // known(): one of the four, same order
    robot.usage_m = r.usage_m;
    robot.poi_revision = r.poi_revision;
    robot.lost = r.lost;
    view.usage_m[r.robot_id] = r.usage_m;
    view.travelled_m[r.robot_id] = r.travelled_m;
  }
}

std::vector<int> SystemMonitor::missing_announces() const {
  std::vector<int> missing;
  for (const Robot& robot : scenario_.robots) {
    if (!announced_.contains(robot.id)) missing.push_back(robot.id);
  }
  return missing;
}

}  // namespace tcf::mission
