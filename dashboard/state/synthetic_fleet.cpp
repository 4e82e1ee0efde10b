#include "dashboard/state/synthetic_fleet.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace tcf::dash {
namespace {

struct SimRobot {
  int id = 0;
  std::string type;
  double speed_mps = 1.0;
  Pose pose;
  double usage_m = 0.0;
  std::vector<TaskSpecMsg> tasks;
  std::size_t next = 0;        // index of the task it works on
  int active_steps_left = -1;  // -1: travelling to tasks[next]
  bool lost = false;
};

constexpr int kPerformSteps = 5;

}  // namespace

SyntheticFleet make_synthetic_fleet(const SyntheticFleetOptions& o) {
  SyntheticFleet out;
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int side = static_cast<int>(std::ceil(std::sqrt(std::max(1, o.robots))));
  const double spacing_m = 3.0;
  // Ground types drive tasks A1 / B / E; the speeds only spread the arrival steps.
  const char* kTypes[] = {"alpha", "delta", "rho", "beta"};
  const double kSpeeds[] = {0.8, 1.0, 1.2, 1.5};
  const char* kTaskTypes[] = {"A1", "B", "E"};
  auto emit = [&](double time_s, Message m) { out.messages.push_back({time_s, std::move(m)}); };

  MissionStatusMsg status;
  status.plan_id = 1;
  status.state = MissionState::kRunning;
  status.scenario = "synthetic-" + std::to_string(o.robots) + "R";
  status.algorithm = "grdta";
  status.tasks_total = o.robots * o.tasks_per_robot;
  status.tasks_assigned = status.tasks_total;
  emit(0.0, status);

  std::vector<SimRobot> robots(static_cast<std::size_t>(std::max(0, o.robots)));
  int task_id = 0;
  for (int i = 0; i < o.robots; ++i) {
    SimRobot& r = robots[static_cast<std::size_t>(i)];
    r.id = i;
    r.type = kTypes[i % 4];
    r.speed_mps = kSpeeds[i % 4];
    r.pose = {spacing_m * (i % side), spacing_m * (i / side), 0.0, 0.0};
    emit(0.0, AnnounceMsg{i, r.type, r.pose, 1e4});
    Pose at = r.pose;
    SequenceMsg seq{i, 1, 0.0, false, {}};
    for (int k = 0; k < o.tasks_per_robot; ++k) {
      const double a = 2.0 * M_PI * unit(rng), d = 1.0 + 4.0 * unit(rng);
      TaskSpecMsg t{task_id++,
                    kTaskTypes[(i + k) % 3],
                    at.x + d * std::cos(a),
                    at.y + d * std::sin(a),
                    0.0,
                    d,
                    {},
                    {}};
      seq.planned_usage_m += d;
      at = {t.x, t.y, 0.0, 0.0};
      seq.tasks.push_back(t);
    }
    r.tasks = seq.tasks;
    emit(0.0, seq);
    ++out.expect.robots_by_type[r.type];
  }
  out.expect.tasks_total = task_id;
  // The lost robots: a seeded sample, lost at the middle step.
  std::vector<int> ids(robots.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
  std::shuffle(ids.begin(), ids.end(), rng);
  const auto lost_count = static_cast<std::size_t>(o.lost_fraction * o.robots);
  out.expect.lost.assign(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(lost_count));
  std::sort(out.expect.lost.begin(), out.expect.lost.end());
  const int lost_step = o.steps / 2;

  auto task_status = [&](double time_s, const SimRobot& r, TaskState state, long long start,
                         long long finish) {
    emit(time_s, TaskStatusMsg{r.tasks[r.next].id, r.id, 1, state, start, finish, r.usage_m});
  };
  for (SimRobot& r : robots) {
    if (!r.tasks.empty()) task_status(0.0, r, TaskState::kTravelling, -1, -1);
  }
  for (int step = 1; step <= o.steps; ++step) {
    const double time_s = step * o.dt_s;
    TruthMsg truth;
    truth.step = step;
    truth.time_s = time_s;
    truth.dt_s = o.dt_s;
    truth.plan_id = 1;
    truth.min_separation_m = spacing_m;
    truth.min_clearance_m = spacing_m;
    for (SimRobot& r : robots) {
      if (step == lost_step &&
          std::binary_search(out.expect.lost.begin(), out.expect.lost.end(), r.id)) {
        r.lost = true;
      }
      AgentPhase phase = AgentPhase::kIdle;
      if (!r.lost && r.next < r.tasks.size()) {
        const TaskSpecMsg& t = r.tasks[r.next];
        if (r.active_steps_left < 0) {  // travelling
          phase = AgentPhase::kTravelling;
          const double dx = t.x - r.pose.x, dy = t.y - r.pose.y, d = std::hypot(dx, dy);
          const double move = std::min(d, r.speed_mps * o.dt_s);
          if (d > 0.0) {
            r.pose.x += dx / d * move;
            r.pose.y += dy / d * move;
            r.pose.yaw_rad = std::atan2(dy, dx);
          }
          r.usage_m += move;
          if (move >= d) {
            r.active_steps_left = kPerformSteps;
            task_status(time_s, r, TaskState::kActive, step, -1);
          }
        } else if (--r.active_steps_left <= 0) {
          phase = AgentPhase::kIdle;
          task_status(time_s, r, TaskState::kDone, step - kPerformSteps, step);
          ++out.expect.tasks_done;
          r.active_steps_left = -1;
          if (++r.next < r.tasks.size()) {
            task_status(time_s, r, TaskState::kTravelling, -1, -1);
            phase = AgentPhase::kTravelling;
          }
        } else {
          phase = AgentPhase::kActive;
        }
      }
      RobotTruthMsg rt;
      rt.robot_id = r.id;
      rt.type = r.type;
      rt.pose = r.pose;
      rt.radius_m = 0.4;
      rt.body_radius_m = 0.25;
      rt.lost = r.lost;
      rt.task_id = (!r.lost && r.next < r.tasks.size()) ? r.tasks[r.next].id : -1;
      rt.phase = phase;
      rt.usage_m = r.usage_m;
      rt.travelled_m = r.usage_m;
      truth.robots.push_back(rt);
    }
    emit(time_s, std::move(truth));
    ++out.expect.truth_messages;
  }
  for (const SimRobot& r : robots) {
    // As the dashboard's robot rows name them (tables.cpp): a robot with a task left is
    // travelling to it or performing it.
    const char* s = r.lost ? "lost" : r.next >= r.tasks.size() ? "done" : "busy";
    ++out.expect.robots_by_status[s];
  }
  status.state = MissionState::kFinished;
  status.tasks_done = out.expect.tasks_done;
  emit(o.steps * o.dt_s, status);
  return out;
}

}  // namespace tcf::dash
