// Properties of replan() over seeded generated scenarios (generator.hpp) planned by GrdTA and
// then interrupted at a random time of their timeline: robots lost at random, the tasks
// finished by then done, some next tasks frozen, a few open tasks cancelled. Checked against
// the full scenario, independently of the remainder replan() builds, and against it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "coordinator/allocation/generator.hpp"
#include "coordinator/allocation/greedy.hpp"
#include "coordinator/allocation/replan.hpp"
#include "coordinator/allocation/replan_remainder.hpp"

namespace tcf::alloc {
namespace {

double planar(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::hypot(b.x() - a.x(), b.y() - a.y());
}

Scenario generated(std::uint64_t seed) {
  Rng rng(seed);
  GeneratorParams p;
  p.tasks = uniform_int(rng, 4, 40);
  p.robots = uniform_int(rng, 2, 6);
  p.area_m = 40.0;
  p.chained_share = 0.4 * uniform01(rng);
  p.capacity_factor = uniform_int(rng, 0, 2) == 0 ? 1.1 + uniform01(rng) : 0.0;
  p.return_to_start = uniform_int(rng, 0, 4) == 0;
  p.common_start = uniform_int(rng, 0, 4) == 0;
  return generate_scenario(p, rng);
}

// The mission's state at a random time of the GrdTA plan's timeline.
ReplanRequest interrupted(const Scenario& s, const AllocationProblem& full, Rng& rng) {
  const Solution plan = greedy_allocate(full);
  const Timeline timeline = *compute_timeline(full, plan);
  const double now = uniform01(rng) * timeline.makespan_s;
  ReplanRequest request;
  request.scenario = &s;
  request.improve_iterations = uniform_int(rng, 0, 2) == 0 ? 0 : 300;
  const double tolerances[] = {-1.0, 0.0, 0.1};
  request.makespan_f_tolerance = tolerances[uniform_int(rng, 0, 2)];
  std::vector<char> lost(s.robots.size());
  for (char& l : lost) l = uniform_int(rng, 0, 2) == 0;
  lost[uniform_int(rng, 0, static_cast<int>(lost.size()) - 1)] = 1;  // at least one
  for (int j = 0; j < full.task_count(); ++j) {
    const TaskTiming& t = timeline.tasks[j];
    if (t.robot >= 0 && t.finish_s <= now) request.done.insert(full.task_id(j));
  }
  for (int i = 0; i < full.robot_count(); ++i) {
    const auto& seq = plan.sequences[i];
    std::vector<int>& ids = request.current[full.robot_id(i)];
    LiveRobot live{full.robot_id(i), s.robots[i].start, 0.0, -1};
    int from = -1;
    std::size_t k = 0;
    for (; k < seq.size() && timeline.tasks[seq[k]].finish_s <= now; ++k) {
      live.usage_m += full.leg_distance(i, from, seq[k]) + full.task_cost(seq[k]);
      live.position_m = s.tasks[seq[k]].location;
      from = seq[k];
    }
    for (std::size_t q = k; q < seq.size(); ++q) ids.push_back(full.task_id(seq[q]));
    if (lost[i]) continue;
    // Its next task is under way (travelling or performing) once its prerequisites are
    // done; freeze it half the time.
    bool ready = k < seq.size();
    for (int p : ready ? full.prerequisites(seq[k]) : std::span<const int>{}) {
      ready = ready && request.done.count(full.task_id(p)) > 0;
    }
    if (ready && uniform_int(rng, 0, 1)) live.frozen_task = full.task_id(seq[k]);
    request.live.push_back(live);
  }
  for (const Task& t : s.tasks) {  // a few cancellations among the open tasks
    bool frozen = false;
    for (const LiveRobot& l : request.live) frozen = frozen || l.frozen_task == t.id;
    if (!frozen && !request.done.count(t.id) && uniform01(rng) < 0.05) {
      request.excluded.insert(t.id);
    }
  }
  return request;
}

void expect_valid(const Scenario& s, const ReplanRequest& request, const ReplanResult& r) {
  std::map<int, int> frozen_of;  // robot id -> frozen task id
  for (const LiveRobot& l : request.live) frozen_of[l.robot_id] = l.frozen_task;
  ASSERT_EQ(r.sequences.size(), request.live.size());
  std::map<int, int> planned;  // task id -> times planned (frozen tasks included)
  for (const auto& [robot_id, ids] : r.sequences) {
    ASSERT_TRUE(frozen_of.count(robot_id));
    if (frozen_of[robot_id] >= 0) {
      ASSERT_FALSE(ids.empty());
      EXPECT_EQ(ids.front(), frozen_of[robot_id]);
    }
    for (int id : ids) {
      ++planned[id];
      EXPECT_FALSE(request.done.count(id)) << "done task " << id << " planned";
      EXPECT_FALSE(request.excluded.count(id)) << "excluded task " << id << " planned";
    }
  }
  std::set<int> unallocatable;
  for (std::size_t k = 0; k < r.unallocatable.size(); ++k) {
    EXPECT_FALSE(r.unallocatable[k].reason.empty());
    if (k > 0) {
      EXPECT_LT(r.unallocatable[k - 1].task_id, r.unallocatable[k].task_id);
    }
    unallocatable.insert(r.unallocatable[k].task_id);
  }
  for (const Task& t : s.tasks) {
    if (request.done.count(t.id) || request.excluded.count(t.id)) continue;
    const int times = planned.count(t.id) ? planned[t.id] : 0;
    EXPECT_EQ(times + static_cast<int>(unallocatable.count(t.id)), 1) << "task " << t.id;
  }
  // Against the full scenario: capacity from the robot's position with the usage so far
  // (eq. 3.14), prerequisites done, frozen or planned earlier on the same robot (3.16, 3.25),
  // and an acyclic wait-for graph including the frozen tasks.
  const AllocationProblem full(s, request.problem);
  Solution whole;
  whole.sequences.assign(s.robots.size(), {});
  for (const LiveRobot& l : request.live) {
    const int i = s.robot_index(l.robot_id);
    const std::vector<int>& ids = r.sequences.at(l.robot_id);
    double usage = l.usage_m;
    Eigen::Vector3d at = l.position_m;
    for (int id : ids) {
      const Task& t = s.tasks[s.task_index(id)];
      usage += planar(at, t.location) + t.cost;
      at = t.location;
      whole.sequences[i].push_back(s.task_index(id));
    }
    const Eigen::Vector3d home = l.frozen_task >= 0
                                     ? s.tasks[s.task_index(l.frozen_task)].location
                                     : l.position_m;  // replan.hpp: home of the remainder
    if (s.return_to_start && ids.size() > (l.frozen_task >= 0 ? 1u : 0u)) {
      usage += planar(at, home);
    }
    if (std::isfinite(s.robots[i].capacity) && l.usage_m <= s.robots[i].capacity) {
      const double committed = l.frozen_task < 0 ? l.usage_m
                                                 : l.usage_m + planar(l.position_m, home) +
                                                       s.tasks[s.task_index(l.frozen_task)].cost;
      if (committed <= s.robots[i].capacity) {
        EXPECT_LE(usage, s.robots[i].capacity + 1e-9) << "robot " << l.robot_id;
      }
    }
    for (std::size_t k = 0; k < ids.size(); ++k) {
      if (k == 0 && l.frozen_task >= 0) continue;  // a frozen task waits for nothing
      for (int p : s.tasks[s.task_index(ids[k])].prerequisites) {
        if (request.done.count(p)) continue;
        const bool earlier_here = std::find(ids.begin(), ids.begin() + k, p) != ids.begin() + k;
        const bool elsewhere =
            planned.count(p) && std::find(ids.begin(), ids.end(), p) == ids.end();
        EXPECT_TRUE(earlier_here || elsewhere) << "task " << ids[k] << " before " << p;
      }
    }
  }
  EXPECT_TRUE(deadlock_free(full, whole));
  // Against the remainder replan() built: admissible, F as evaluated.
  const Remainder rem = build_remainder(request);
  if (!rem.problem) return;
  Solution part;
  part.sequences.assign(rem.problem->robot_count(), {});
  for (int i = 0; i < rem.problem->robot_count(); ++i) {
    const std::vector<int>& ids = r.sequences.at(rem.problem->robot_id(i));
    for (std::size_t k = rem.frozen[i] >= 0 ? 1 : 0; k < ids.size(); ++k) {
      part.sequences[i].push_back(rem.problem->task_index(ids[k]));
    }
  }
  evaluate(*rem.problem, part);
  EXPECT_EQ(find_violation(*rem.problem, part), std::nullopt);
  EXPECT_DOUBLE_EQ(part.eval.objective, r.objective);
  // GrdTA from scratch on the same remainder is one of the candidates: never more tasks, and
  // F never lower but for what the makespan polish may give up.
  const Solution greedy = greedy_allocate(*rem.problem);
  EXPECT_GE(part.eval.allocated, greedy.eval.allocated);
  if (part.eval.allocated == greedy.eval.allocated) {
    const double slack = std::max(0.0, request.makespan_f_tolerance);
    EXPECT_LE(part.eval.objective, (1.0 + slack) * greedy.eval.objective + 1e-9);
  }
}

TEST(replan, properties_hold_on_generated_interrupted_missions) {
  int with_frozen = 0, with_unallocatable = 0, with_moves = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scenario s = generated(seed);
    const AllocationProblem full(s, {});
    Rng rng(seed * 31);
    const ReplanRequest request = interrupted(s, full, rng);
    Rng a(seed), b(seed);
    const ReplanResult r = replan(request, a);
    expect_valid(s, request, r);
    const ReplanResult again = replan(request, b);  // same seed, same result
    EXPECT_EQ(again.sequences, r.sequences);
    EXPECT_EQ(again.moved, r.moved);
    EXPECT_EQ(again.objective, r.objective);
    EXPECT_EQ(again.unallocatable.size(), r.unallocatable.size());
    for (const LiveRobot& l : request.live) with_frozen += l.frozen_task >= 0;
    with_unallocatable += !r.unallocatable.empty();
    with_moves += !r.moved.empty();
  }
  // The loop exercises what it claims to (counts of this fixed seed range).
  EXPECT_GT(with_frozen, 50);
  EXPECT_GT(with_unallocatable, 50);
  EXPECT_GT(with_moves, 100);
}

}  // namespace
}  // namespace tcf::alloc
