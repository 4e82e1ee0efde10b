#include "coordinator/mission/mission_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/core/error.hpp"
#include "common/perception/matching.hpp"
#include "common/perception/poi_report.hpp"
#include "coordinator/mission/path_usage.hpp"

namespace tcf::mission {
namespace {
using nlohmann::json;

// F from usages: C + max u_i (eq. 3.12) or C (eq. 3.26) as the allocation's objective says.
double objective(const alloc::AllocationResult& a, double total, double max_usage) {
  return alloc::objective_of(a.objective, total, max_usage);
}

// [{robot, step, tag_id, position: [x, y, z]}] by step, then robot (stable: a robot's
// detections of one frame keep their order).
json detections_to_json(std::vector<perception::RawObservation> detections) {
  std::stable_sort(detections.begin(), detections.end(), [](const auto& a, const auto& b) {
    return a.step != b.step ? a.step < b.step : a.robot_id < b.robot_id;
  });
  json out = json::array();
  for (const perception::RawObservation& d : detections) {
    out.push_back({{"robot", d.robot_id},
                   {"step", d.step},
                   {"tag_id", d.tag_id},
                   {"position", {d.position_m.x(), d.position_m.y(), d.position_m.z()}}});
  }
  return out;
}
json replans_to_json(const OnlineMission* online) {
  json out = json::array();
  if (online == nullptr) return out;
  for (const ReplanRecord& r : online->replans()) {
    out.push_back({{"plan_id", r.plan_id},
                   {"step", r.step},
                   {"reason", r.reason},
                   {"tasks_moved", r.moved},
                   {"tasks_added", r.added},
                   {"tasks_cancelled", r.cancelled},
                   {"unallocatable", r.unallocatable},
                   {"runtime_s", r.runtime_s}});
  }
  return out;
}

// Wall-clock seconds from a to b, rounded to the microsecond (null when either is unknown).
json wall_span_s(double a, double b) {
  if (a <= 0.0 || b <= 0.0) return nullptr;
  return std::round((b - a) * 1e6) / 1e6;
}

json requests_to_json(const OnlineMission* online,
                      const std::map<std::string, RequestTiming>* timings) {
  json out = json::array();
  if (online == nullptr) return out;
  for (const auto& [id, r] : online->answered()) {
    json entry = {{"request_id", id}, {"accepted", r.accepted}, {"task_id", r.task_id}};
    if (r.accepted) {
      entry["plan_id"] = r.plan_id;
      entry["robot"] = r.robot_id;
      entry["step"] = r.step;
    }
    if (!r.reason.empty()) entry["reason"] = r.reason;
    // Where its answer's time went, as this coordinator saw it (a restarted one has no
    // timing of requests its predecessor took).
    if (timings != nullptr && timings->contains(id)) {
      const RequestTiming& t = timings->at(id);
      entry["taken_after_write_s"] = wall_span_s(t.written_unix_s, t.taken_unix_s);
      entry["replied_after_take_s"] = wall_span_s(t.taken_unix_s, t.replied_unix_s);
    }
    out.push_back(std::move(entry));
  }
  return out;
}
}  // namespace

json make_report(const ReportInputs& in) {
  const Scenario& scenario = *in.scenario;
  const alloc::AllocationResult& allocation = *in.allocation;
  const MissionTracker& tracker = *in.tracker;
  const double dt = in.truth != nullptr ? in.truth->dt_s : 0.0;
  const long long steps = in.truth != nullptr ? in.truth->step : 0;

  json robots = json::array();
  double actual_total = 0.0;
  double actual_max = 0.0;
  int no_progress_total = 0;
  json no_progress_of = json::object();  // robot id -> events
  for (const alloc::RobotPlan& plan : allocation.robots) {
    const Robot& robot =
        scenario.robots[static_cast<std::size_t>(scenario.robot_index(plan.robot_id))];
    double actual = 0.0;
    double travelled = 0.0;
    if (in.truth != nullptr && in.truth->usage_m.contains(plan.robot_id)) {
      actual = in.truth->usage_m.at(plan.robot_id);
      travelled = in.truth->travelled_m.at(plan.robot_id);
    } else if (in.robots->contains(plan.robot_id)) {
      actual = in.robots->at(plan.robot_id).usage_m;
    }
    int done = 0;
    for (const TaskRecord& record : tracker.tasks()) {
      if (record.robot == plan.robot_id && record.phase == TaskPhase::kDone) ++done;
    }
    actual_total += actual;
    actual_max = std::max(actual_max, actual);
    const bool lost =
        std::binary_search(in.lost_robots.begin(), in.lost_robots.end(), plan.robot_id);
    const auto seen = in.robots->find(plan.robot_id);
    const int no_progress = seen != in.robots->end() ? seen->second.no_progress_events : 0;
    no_progress_total += no_progress;
    no_progress_of[std::to_string(plan.robot_id)] = no_progress;
    robots.push_back(
        {{"id", plan.robot_id},
         {"type", to_string(robot.type)},
         {"sequence", plan.task_ids},
         {"planned_usage", plan.usage},
         {"planned_path_usage", path_usage(scenario, plan.robot_id, plan.task_ids, in.legs)},
         {"actual_usage", actual},
         {"travelled_m", travelled},
         {"tasks_done", done},
         {"lost", lost},
         {"no_progress_events", no_progress},
         {"unfinished_tasks", tracker.unfinished_of(plan.robot_id)},
         {"final_sequence", tracker.sequence_of(plan.robot_id)},
         {"planned_finish_s", plan.finish_s}});
  }

  json tasks = json::array();
  double makespan = 0.0;
  for (const TaskRecord& record : tracker.tasks()) {
    json planned_start = nullptr;
    json planned_finish = nullptr;
    for (const alloc::TaskTime& t : allocation.timeline) {
      if (t.task_id == record.id) {
        planned_start = t.start_s;
        planned_finish = t.finish_s;
      }
    }
    if (record.phase == TaskPhase::kDone && record.finish_step >= 0) {
      makespan = std::max(makespan, static_cast<double>(record.finish_step) * dt);
    }
    const Task& task = scenario.tasks[static_cast<std::size_t>(scenario.task_index(record.id))];
    json entry = {{"id", record.id},
                  {"type", to_string(task.type)},
                  {"location", {task.location.x(), task.location.y(), task.location.z()}},
                  {"robot", record.robot},
                  {"assigned_to", record.assigned_to},
                  {"source", to_string(record.source)},
                  {"state", to_string(record.phase)},
                  {"start_step", record.start_step},
                  {"finish_step", record.finish_step},
                  {"start_s", record.start_step >= 0 ? json(record.start_step * dt) : json()},
                  {"finish_s", record.finish_step >= 0 ? json(record.finish_step * dt) : json()},
                  {"planned_start_s", planned_start},
                  {"planned_finish_s", planned_finish}};
    if (!record.reason.empty()) entry["reason"] = record.reason;
    if (record.requested_step >= 0) entry["requested_step"] = record.requested_step;
    if (record.source_tag >= 0) {
      entry["source_tag"] = record.source_tag;
      for (const Poi& poi : in.ground_truth_pois) {
        if (poi.tag_id == record.source_tag) {
          entry["location_error_m"] = (task.location.head<2>() - poi.position.head<2>()).norm();
        }
      }
    }
    tasks.push_back(std::move(entry));
  }

  json report;
  report["scenario"] = scenario.name;
  // Where tcf evaluate-pois and tcf plot mission find the ground truth and the tasks (a
  // thesis CSV task list has no POIs).
  const std::filesystem::path scenario_file = scenario.source_path;
  if (!scenario_file.empty() && scenario_file.extension() != ".csv")
    report["scenario_file"] = std::filesystem::absolute(scenario_file).string();
  report["algorithm"] = alloc::to_string(allocation.algorithm);
  report["objective"] = alloc::to_string(allocation.objective);
  report["seed"] = in.seed;
  // The constraints the allocation switched off (coordinator --ignore), so a report says how
  // its plan was made.
  json ignored = json::array();
  if (!in.constraints.prerequisites) ignored.push_back("prerequisites");
  if (!in.constraints.suitability) ignored.push_back("suitability");
  if (!in.constraints.capacity) ignored.push_back("capacity");
  report["ignored_constraints"] = ignored;
  report["completed"] = tracker.completed();
  report["end_reason"] = in.end_reason;
  report["steps"] = steps;
  report["dt_s"] = dt;
  report["sim_time_s"] = in.truth != nullptr ? in.truth->time_s : 0.0;
  report["makespan_s"] = makespan;
  report["planned_makespan_s"] = allocation.makespan_s;
  report["wall_time_s"] = in.wall_time_s;
  report["announce_wall_s"] = in.announce_wall_s;
  report["step_rate_hz"] = in.wall_time_s > 0 ? static_cast<double>(steps) / in.wall_time_s : 0.0;
  report["min_separation_m"] = in.truth != nullptr ? in.truth->min_separation_m : 0.0;
  report["min_clearance_m"] = in.truth != nullptr ? in.truth->min_clearance_m : 0.0;
  // Body to blocking obstacle; 1e9, as the sim writes, when none blocks a robot.
  report["min_obstacle_clearance_m"] =
      in.truth != nullptr ? in.truth->min_obstacle_clearance_m : 1e9;
  report["lost_robots"] = in.lost_robots;
  report["coordinator_restarts"] = in.coordinator_restarts;
  // The agents' no-progress events (WaypointFollower::watch_progress), from their last
  // fleet/state: each one a robot that got no closer to a waypoint for the watch's time.
  report["no_progress_events"] = {{"total", no_progress_total}, {"robots", no_progress_of}};
  ProcessRestarts restarts = in.restarts;
  restarts.coordinator = in.coordinator_restarts;  // its journal's count is the exact one
  report["restarts"] = to_json(restarts);
  report["replans"] = replans_to_json(in.online);
  report["requests"] = requests_to_json(in.online, in.request_timings);
  report["tasks_cancelled"] = tracker.count(TaskPhase::kCancelled);
  report["tasks_unallocatable"] = tracker.count(TaskPhase::kUnallocatable);
  report["tasks_total"] = scenario.tasks.size();
  report["tasks_assigned"] = tracker.assigned_count();
  report["tasks_done"] = tracker.done_count();
  report["tasks_unassigned"] = allocation.unallocated;
  report["planned_total_cost_m"] = allocation.total_cost;
  report["actual_total_cost_m"] = actual_total;
  report["planned_objective"] = allocation.objective_value;
  report["actual_objective"] = objective(allocation, actual_total, actual_max);
  report["allocation_runtime_s"] = allocation.runtime_s;
  report["robots"] = robots;
  report["tasks"] = tasks;
  const std::vector<perception::PoiEstimate> fused = perception::fuse_estimates(in.poi_estimates);
  report["sensing"] = perception::sensing_to_json(scenario.sensing);  // what the errors include
  report["pois"] = perception::estimates_to_json(fused);
  report["poi_detections"] = detections_to_json(in.poi_detections);
  if (!in.ground_truth_pois.empty()) {
    perception::EvaluationParams params;
    params.roofs = perception::roof_footprints(scenario.environment);  // hidden from above
    report["poi_evaluation"] =
        perception::evaluation_to_json(perception::evaluate(fused, in.ground_truth_pois, params));
  }
  return report;
}

void write_report(const nlohmann::json& report, const std::string& path) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary);
    if (!out) throw InputError(path + ": cannot write the mission report");
    out << report.dump(2) << '\n';
    if (!out) throw InputError(path + ": cannot write the mission report");
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace tcf::mission
