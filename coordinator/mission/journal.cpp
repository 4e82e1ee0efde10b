#include "coordinator/mission/journal.hpp"

#include <fstream>

#include "common/core/error.hpp"
#include "coordinator/mission/online_mission.hpp"

namespace tcf::mission {
using nlohmann::json;

json allocation_to_json(const alloc::AllocationResult& a) {
  json robots = json::array();
  for (const alloc::RobotPlan& p : a.robots) {
    robots.push_back(
        {{"id", p.robot_id}, {"tasks", p.task_ids}, {"usage", p.usage}, {"finish_s", p.finish_s}});
  }
  json timeline = json::array();
  for (const alloc::TaskTime& t : a.timeline) {
    timeline.push_back({{"task", t.task_id},
                        {"robot", t.robot_id},
                        {"arrive_s", t.arrive_s},
                        {"start_s", t.start_s},
                        {"finish_s", t.finish_s}});
  }
  return {{"scenario", a.scenario},
          {"algorithm", alloc::to_string(a.algorithm)},
          {"objective", alloc::to_string(a.objective)},
          {"robots", robots},
          {"objective_value", a.objective_value},
          {"total_cost", a.total_cost},
          {"max_usage", a.max_usage},
          {"equality_index", a.equality_index},
          {"allocated_tasks", a.allocated_tasks},
          {"unallocated", a.unallocated},
          {"makespan_s", a.makespan_s},
          {"timeline", timeline},
          {"iterations", a.iterations},
          {"runtime_s", a.runtime_s}};
}

alloc::AllocationResult allocation_from_json(const json& j) {
  alloc::AllocationResult a;
  a.scenario = j.at("scenario").get<std::string>();
  const auto algorithm = alloc::algorithm_from_string(j.at("algorithm").get<std::string>());
  const auto objective = alloc::objective_from_string(j.at("objective").get<std::string>());
  if (!algorithm || !objective) throw InputError("allocation: unknown algorithm or objective");
  a.algorithm = *algorithm;
  a.objective = *objective;
  for (const json& r : j.at("robots")) {
    a.robots.push_back({r.at("id").get<int>(), r.at("tasks").get<std::vector<int>>(),
                        r.at("usage").get<double>(), r.at("finish_s").get<double>()});
  }
  a.objective_value = j.at("objective_value").get<double>();
  a.total_cost = j.at("total_cost").get<double>();
  a.max_usage = j.at("max_usage").get<double>();
  a.equality_index = j.at("equality_index").get<double>();
  a.allocated_tasks = j.at("allocated_tasks").get<int>();
  a.unallocated = j.at("unallocated").get<std::vector<int>>();
  a.makespan_s = j.at("makespan_s").get<double>();
  for (const json& t : j.at("timeline")) {
    a.timeline.push_back({t.at("task").get<int>(), t.at("robot").get<int>(),
                          t.at("arrive_s").get<double>(), t.at("start_s").get<double>(),
                          t.at("finish_s").get<double>()});
  }
  a.iterations = j.at("iterations").get<long>();
  a.runtime_s = j.at("runtime_s").get<double>();
  return a;
}

json tracker_to_json(const MissionTracker& tracker) {
  json tasks = json::array();
  for (const TaskRecord& r : tracker.tasks()) {
    tasks.push_back({{"id", r.id},
                     {"robot", r.robot},
                     {"phase", static_cast<int>(r.phase)},
                     {"start_step", r.start_step},
                     {"finish_step", r.finish_step},
                     {"assigned_to", r.assigned_to},
                     {"assigned_plan", r.assigned_plan},
                     {"source", static_cast<int>(r.source)},
                     {"requested_step", r.requested_step},
                     {"source_tag", r.source_tag},
                     {"reason", r.reason}});
  }
  json sequences = json::object();
  for (const TaskRecord& r : tracker.tasks()) {
    if (r.robot >= 0) sequences[std::to_string(r.robot)] = tracker.sequence_of(r.robot);
  }
  return {{"plan_id", tracker.plan_id()}, {"tasks", tasks}, {"sequences", sequences}};
}

void tracker_from_json(const json& j, MissionTracker& tracker) {
  std::map<int, std::vector<int>> sequences;
  for (const auto& [robot, ids] : j.at("sequences").items()) {
    sequences[std::stoi(robot)] = ids.get<std::vector<int>>();
  }
  std::vector<TaskRecord> records;
  for (const json& t : j.at("tasks")) {
    TaskRecord r;
    r.id = t.at("id").get<int>();
    r.robot = t.at("robot").get<int>();
    r.phase = static_cast<TaskPhase>(t.at("phase").get<int>());
    r.start_step = t.at("start_step").get<long long>();
    r.finish_step = t.at("finish_step").get<long long>();
    r.assigned_to = t.at("assigned_to").get<std::vector<int>>();
    r.assigned_plan = t.at("assigned_plan").get<int>();
    r.source = static_cast<TaskSource>(t.at("source").get<int>());
    r.requested_step = t.at("requested_step").get<long long>();
    r.source_tag = t.at("source_tag").get<int>();
    r.reason = t.at("reason").get<std::string>();
    records.push_back(std::move(r));
  }
  tracker.restore(j.at("plan_id").get<int>(), records, sequences);
}

json read_journal(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the coordinator journal (--resume needs it)");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace tcf::mission

namespace tcf::mission {
namespace {
json record_to_json(const ReplanRecord& r) {
  return {{"plan_id", r.plan_id},
          {"step", r.step},
          {"reason", r.reason},
          {"moved", r.moved},
          {"added", r.added},
          {"cancelled", r.cancelled},
          {"unallocatable", r.unallocatable},
          {"runtime_s", r.runtime_s}};
}

ReplanRecord record_from_json(const json& j) {
  ReplanRecord r;
  r.plan_id = j.at("plan_id").get<int>();
  r.step = j.at("step").get<long long>();
  r.reason = j.at("reason").get<std::string>();
  r.moved = j.at("moved").get<std::vector<int>>();
  r.added = j.at("added").get<std::vector<int>>();
  r.cancelled = j.at("cancelled").get<std::vector<int>>();
  r.unallocatable = j.at("unallocatable").get<std::vector<int>>();
  r.runtime_s = j.at("runtime_s").get<double>();
  return r;
}
}  // namespace

json journal_to_json(const JournalHeader& header, const OnlineMission& online,
                     const alloc::AllocationResult& allocation) {
  json added = json::array();
  for (const int id : online.added_tasks()) {
    const Scenario& mission = online.mission();
    const Task& task = mission.tasks[static_cast<std::size_t>(mission.task_index(id))];
    added.push_back({{"task", task_to_yaml(task)},
                     {"source", static_cast<int>(online.tracker().find(id)->source)}});
  }
  json replans = json::array();
  for (const ReplanRecord& r : online.replans()) replans.push_back(record_to_json(r));
  json answered = json::array();
  for (const auto& [id, r] : online.answered()) {
    answered.push_back({{"request_id", id},
                        {"accepted", r.accepted},
                        {"task_id", r.task_id},
                        {"plan_id", r.plan_id},
                        {"robot", r.robot_id},
                        {"step", r.step},
                        {"reason", r.reason}});
  }
  return {{"hold_counter", header.hold_counter},
          {"restarts", header.restarts},
          {"started_unix_s", header.started_unix_s},
          {"plan_id", online.plan_id()},
          {"last_hold_step", online.last_hold_step()},
          {"lost", online.lost()},
          {"added", added},
          {"replans", replans},
          {"answered", answered},
          {"rng", online.rng_state()},
          {"tracker", tracker_to_json(online.tracker())},
          {"allocation", allocation_to_json(allocation)}};
}

JournalHeader restore_journal(const json& j, OnlineMission& online) {
  JournalHeader header;
  header.hold_counter = j.at("hold_counter").get<long>();
  header.restarts = j.at("restarts").get<int>();
  header.started_unix_s = j.at("started_unix_s").get<double>();
  OnlineMission::Saved saved;
  saved.plan_id = j.at("plan_id").get<int>();
  saved.last_hold_step = j.at("last_hold_step").get<long long>();
  saved.lost = j.at("lost").get<std::set<int>>();
  for (const json& a : j.at("added")) {
    saved.added.emplace_back(parse_task_text(a.at("task").get<std::string>(), online.mission()),
                             static_cast<TaskSource>(a.at("source").get<int>()));
  }
  for (const json& r : j.at("replans")) saved.replans.push_back(record_from_json(r));
  for (const json& a : j.at("answered")) {
    TaskRequestReplyOut r{a.at("request_id").get<std::string>(),
                          a.at("accepted").get<bool>(),
                          a.at("task_id").get<int>(),
                          a.at("plan_id").get<int>(),
                          a.at("robot").get<int>(),
                          a.at("step").get<long long>(),
                          a.at("reason").get<std::string>()};
    saved.answered[r.request_id] = r;
  }
  saved.rng_state = j.value("rng", std::string());  // journals before it have none
  online.restore(saved);
  tracker_from_json(j.at("tracker"), online.tracker());
  return header;
}

}  // namespace tcf::mission
