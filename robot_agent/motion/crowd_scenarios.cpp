#include "robot_agent/motion/crowd_scenarios.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>

#include "common/core/cpu_time.hpp"
#include "common/core/error.hpp"
#include "robot_agent/motion/obstacle_set.hpp"
#include "robot_agent/motion/rvo2_examples.hpp"

namespace tcf::motion {

std::vector<std::string> crowd_scenario_names() {
  return {"circle",      "table-a17-1", "table-a17-2", "table-a17-3", "table-a22-1",
          "table-a22-2", "table-a22-3", "blocks",      "roadmap"};
}

CrowdScenario circle_scenario(int n, Planner planner) {
  if (n < 2)
    throw InputError("circle scenario: --agents must be >= 2 (got " + std::to_string(n) + ")");
  CrowdScenario s;
  s.name = "circle";
  s.crowd.dt_s = 0.25;
  const double radius = 0.8 * n;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    CrowdAgentSpec agent;
    agent.start_m = radius * Eigen::Vector2d(std::cos(a), std::sin(a));
    agent.goal_m = -agent.start_m;
    agent.body_radius_m = 1.5;
    agent.params.planner = planner;
    agent.params.radius_m = 1.5;
    agent.params.max_speed_mps = 2.0;
    agent.params.pref_speed_mps = 1.0;
    agent.params.neighbor_dist_m = 15.0;
    agent.params.max_neighbors = 10;
    agent.params.time_horizon_s = 10.0;
    agent.params.goal_tolerance_m = 1.5;
    s.agents.push_back(agent);
  }
  // Straight-line time is 2 r / (1 m/s) = 1.6 n s = 6.4 n steps; allow four times that.
  s.default_steps_max = std::max(1000, 26 * n);
  return s;
}

namespace {

CrowdScenario small_scenario(const std::string& name, Planner planner,
                             const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& legs,
                             double radius, double yaw_rate, KinematicModel model) {
  CrowdScenario s;
  s.name = name;
  s.crowd.dt_s = 0.25;
  for (const auto& [start, goal] : legs) {
    CrowdAgentSpec agent;
    agent.start_m = start;
    agent.goal_m = goal;
    const Eigen::Vector2d d = goal - start;
    agent.yaw_rad = std::atan2(d.y(), d.x());
    agent.body_radius_m = 0.16;
    agent.params.planner = planner;
    agent.params.model = model;
    agent.params.radius_m = radius;
    agent.params.max_speed_mps = 0.26;
    agent.params.pref_speed_mps = 0.26;
    agent.params.max_yaw_rate_radps = yaw_rate;
    agent.params.neighbor_dist_m = 1e6;  // every robot sees every other (Appendix A3)
    agent.params.max_neighbors = static_cast<int>(legs.size()) - 1;
    agent.params.time_horizon_s = 10.0;
    agent.params.goal_tolerance_m = 0.05;
    s.agents.push_back(agent);
  }
  s.default_steps_max = 2000;
  return s;
}

using Leg = std::pair<Eigen::Vector2d, Eigen::Vector2d>;

}  // namespace

CrowdScenario table_a17_scenario(int which, Planner planner) {
  static const std::vector<Leg> legs[3] = {
      {{{2, 2}, {-2, 2}}, {{-2, -2}, {2, 2}}, {{-2, 2}, {0, 0}}, {{2, -2}, {-2, 2}}},
      {{{0, 0}, {3, 3}}, {{2, 0}, {0, 6}}, {{4, 0}, {0, 4}}, {{6, 0}, {0, 2}}},
      {{{0, 0}, {4, 0}}, {{2, 0}, {6, 0}}, {{4, 0}, {0, 0}}, {{6, 0}, {2, 0}}}};
  if (which < 1 || which > 3) throw InputError("table A.17 has scenarios 1-3");
  return small_scenario("table-a17-" + std::to_string(which), planner, legs[which - 1], 0.21, 1.82,
                        KinematicModel::kHolonomic);
}

CrowdScenario table_a22_scenario(int which, Planner planner) {
  static const std::vector<Leg> legs[3] = {{{{-2, 1}, {-2, -1}}, {{-2, -1}, {-2, 1}}},
                                           {{{-2, -1}, {2, 1}}, {{-2, 1}, {2, -1}}},
                                           {{{2, 1}, {2, -1}}, {{2, -1}, {2, 0}}}};
  if (which < 1 || which > 3) throw InputError("table A.22 has scenarios 1-3");
  return small_scenario("table-a22-" + std::to_string(which), planner, legs[which - 1], 0.3, 1.82,
                        KinematicModel::kDifferentialDrive);
}

CrowdScenario make_crowd_scenario(const std::string& name, int n, Planner planner) {
  if (name == "circle") return circle_scenario(n, planner);
  if (name == "blocks") return blocks_scenario(planner);
  if (name == "roadmap") return roadmap_scenario(planner);
  for (int k = 1; k <= 3; ++k) {
    if (name == "table-a17-" + std::to_string(k)) return table_a17_scenario(k, planner);
    if (name == "table-a22-" + std::to_string(k)) return table_a22_scenario(k, planner);
  }
  throw InputError("unknown crowd scenario '" + name +
                   "' (circle, table-a17-1..3, table-a22-1..3, blocks, roadmap)");
}

namespace {

// Bounding box of an obstacle polygon, for the audit's cheap rejection.
struct PolygonBox {
  Eigen::Vector2d min, max;
  double distance(const Eigen::Vector2d& p) const {
    return (p - p.cwiseMax(min).cwiseMin(max)).norm();
  }
};

std::vector<PolygonBox> polygon_boxes(const CrowdScenario& s) {
  std::vector<PolygonBox> boxes;
  for (const auto& polygon : s.obstacles) {
    PolygonBox b{polygon.front(), polygon.front()};
    for (const Eigen::Vector2d& v : polygon) {
      b.min = b.min.cwiseMin(v);
      b.max = b.max.cwiseMax(v);
    }
    boxes.push_back(b);
  }
  return boxes;
}

// Collisions and the smallest centre distance of the current positions. A few agents: every
// pair (cheaper than building a tree each step); many: the k-d tree. Same counts and distance.
void measure_pairs(const CrowdScenario& s, KdTree& tree, const std::vector<Eigen::Vector2d>& pos,
                   double max_body, CrowdRunResult& r) {
  constexpr std::size_t kAllPairsAgents = 256;
  const std::size_t n = pos.size();
  if (n <= kAllPairsAgents) {
    double min_d2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      const double bi = s.agents[i].body_radius_m;
      for (std::size_t j = i + 1; j < n; ++j) {
        const double dx = pos[j].x() - pos[i].x(), dy = pos[j].y() - pos[i].y();
        const double d2 = dx * dx + dy * dy;
        const double b = bi + s.agents[j].body_radius_m;
        min_d2 = std::min(min_d2, d2);
        if (d2 < b * b) ++r.collisions;
      }
    }
    if (n > 1) r.min_separation_m = std::min(r.min_separation_m, std::sqrt(min_d2));
    return;
  }
  tree.build(pos);
  KdTree::Neighbor nearest{};
  for (std::size_t ui = 0; ui < n; ++ui) {
    const int i = static_cast<int>(ui);
    if (tree.nearest(pos[ui], i, std::numeric_limits<double>::infinity(), 1, &nearest) == 1) {
      r.min_separation_m = std::min(r.min_separation_m, std::sqrt(nearest.dist_sq));
    }
    const double bi = s.agents[ui].body_radius_m;
    tree.within(pos[ui], bi + max_body, [&](int j, double d2) {
      if (j <= i) return;
      const double b = bi + s.agents[static_cast<std::size_t>(j)].body_radius_m;
      if (d2 < b * b) ++r.collisions;
    });
  }
}

// Collisions and the smallest centre distance of the positions `pos` of one step; clearance
// from the obstacles.
void measure(const CrowdScenario& s, KdTree& tree, const std::vector<PolygonBox>& boxes,
             const std::vector<Eigen::Vector2d>& pos, CrowdRunResult& r) {
  const int n = static_cast<int>(pos.size());
  double max_body = 0.0;
  for (int i = 0; i < n; ++i) {
    max_body = std::max(max_body, s.agents[static_cast<std::size_t>(i)].body_radius_m);
  }
  measure_pairs(s, tree, pos, max_body, r);
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const double bi = s.agents[ui].body_radius_m;
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      // The box is no farther than the polygon: skip it if even the box is clear of the body
      // by more than the smallest clearance so far.
      const double d_box = boxes[k].distance(pos[ui]);
      if (d_box >= bi && d_box - bi >= r.min_obstacle_clearance_m) continue;
      const double d = polygon_distance(s.obstacles[k], pos[ui]);
      r.min_obstacle_clearance_m = std::min(r.min_obstacle_clearance_m, d - bi);
      if (d < bi - 1e-6) ++r.obstacle_violations;
    }
  }
}

bool reached(const CrowdPlanner& planner, const CrowdScenario& s, int i) {
  if (!s.make_steering) return planner.arrived(i);
  const double r = s.reach_radius_m;
  return (planner.position(i) - s.agents[static_cast<std::size_t>(i)].goal_m).squaredNorm() <=
         r * r;
}

}  // namespace

CrowdRunResult run_crowd(const CrowdScenario& scenario, const CrowdRunOptions& options) {
  CrowdParams crowd = scenario.crowd;
  crowd.threads = std::max(1, options.threads);
  CrowdPlanner planner(crowd);
  for (const CrowdAgentSpec& a : scenario.agents) {
    const int id = planner.add_agent(a.start_m, a.params, a.yaw_rad);
    planner.set_goal(id, a.goal_m);
  }
  for (const auto& polygon : scenario.obstacles) planner.add_obstacle(polygon);
  planner.process_obstacles();
  std::unique_ptr<CrowdSteering> steering;
  if (scenario.make_steering) {
    steering = scenario.make_steering(scenario.seed);
    steering->start(planner);
  }
  CrowdRunResult r;
  r.scenario = scenario.name;
  r.planner = scenario.agents.empty() ? "" : to_string(scenario.agents[0].params.planner);
  r.agents = planner.size();
  r.threads = crowd.threads;
  r.min_separation_m = std::numeric_limits<double>::infinity();
  r.min_obstacle_clearance_m = std::numeric_limits<double>::infinity();
  r.arrival_step.assign(scenario.agents.size(), -1);
  const int steps_max = options.steps_max >= 0 ? options.steps_max : scenario.default_steps_max;
  KdTree metric_tree;
  const std::vector<PolygonBox> boxes = polygon_boxes(scenario);
  const std::size_t n = scenario.agents.size();
  std::vector<Eigen::Vector2d> pos(n);
  const auto snapshot = [&planner](std::vector<Eigen::Vector2d>& out) {
    for (int i = 0; i < planner.size(); ++i) out[static_cast<std::size_t>(i)] = planner.position(i);
  };
  snapshot(pos);
  measure(scenario, metric_tree, boxes, pos, r);
  if (options.record) r.trajectory.push_back(pos);

  // The clocks run over batches of steps and stop for the audit of the batch's positions:
  // reading the process CPU clock is a system call (about 2 us on a virtual machine, against
  // some 40 us for a 100-agent step), so it is read once per batch, not twice per step. The
  // timed part of a step is the steering, the compute, the arrival check, the apply and the
  // copy of the positions for the audit.
  constexpr std::size_t kBatchSteps = 64;
  std::vector<std::vector<Eigen::Vector2d>> batch(kBatchSteps, std::vector<Eigen::Vector2d>(n));
  std::size_t batched = 0;
  using Clock = std::chrono::steady_clock;
  Clock::duration busy{};
  double cpu_ms = 0.0;
  bool timing = false;
  Clock::time_point t0;
  double c0 = 0.0;
  const auto stop_clocks = [&] {
    if (!timing) return;
    busy += Clock::now() - t0;
    cpu_ms += (process_cpu_s() - c0) * 1e3;
    timing = false;
  };
  std::vector<Eigen::Vector2d> settled_at;
  const auto audit = [&](bool settling) {
    for (std::size_t b = 0; b < batched; ++b) {
      measure(scenario, metric_tree, boxes, batch[b], r);
      if (options.record) r.trajectory.push_back(batch[b]);
      if (settling) {
        for (std::size_t i = 0; i < n; ++i) {
          r.settle_motion_m = std::max(r.settle_motion_m, (batch[b][i] - settled_at[i]).norm());
        }
      }
    }
    batched = 0;
  };
  int settle_left = -1;  // counts down once everyone arrived
  for (int step = 0;; ++step) {
    if (!timing && settle_left < 0) {
      timing = true;
      c0 = process_cpu_s();
      t0 = Clock::now();
    }
    if (steering) steering->steer(planner);
    planner.compute_velocities();
    bool all_reached = true;
    for (int i = 0; i < planner.size(); ++i) {
      const bool in = reached(planner, scenario, i);
      all_reached = all_reached && in;
      if (in && r.arrival_step[static_cast<std::size_t>(i)] < 0) {
        r.arrival_step[static_cast<std::size_t>(i)] = step;
      }
    }
    if (settle_left < 0 && all_reached) {
      // The timed steps end here (this step's compute, part of no timed step, is counted
      // too: a slight overcount).
      stop_clocks();
      audit(false);
      r.all_arrived = true;
      r.steps = step;
      settle_left = options.settle_steps;
      settled_at.resize(n);
      snapshot(settled_at);
    }
    if (settle_left == 0 || (settle_left < 0 && step >= steps_max)) {
      if (settle_left < 0) r.steps = step;
      stop_clocks();
      break;
    }
    if (settle_left > 0) --settle_left;
    planner.apply();
    snapshot(batch[batched++]);
    if (batched == kBatchSteps || settle_left >= 0) {
      stop_clocks();
      audit(settle_left >= 0);
    }
  }
  audit(settle_left >= 0);
  for (int i = 0; i < planner.size(); ++i) {
    const auto ui = static_cast<std::size_t>(i);
    r.max_goal_error_m =
        std::max(r.max_goal_error_m, (planner.position(i) - scenario.agents[ui].goal_m).norm());
  }
  r.ms_per_step =
      r.steps > 0 ? std::chrono::duration<double, std::milli>(busy).count() / r.steps : 0.0;
  r.cpu_ms_per_step = r.steps > 0 ? cpu_ms / r.steps : 0.0;
  return r;
}

nlohmann::json to_json(const CrowdRunResult& r) {
  nlohmann::json j = {{"scenario", r.scenario},
                      {"agents", r.agents},
                      {"planner", r.planner},
                      {"threads", r.threads},
                      {"steps", r.steps},
                      {"all_arrived", r.all_arrived},
                      {"collisions", r.collisions},
                      {"min_separation_m", r.min_separation_m},
                      {"max_goal_error_m", r.max_goal_error_m},
                      {"settle_motion_m", r.settle_motion_m},
                      {"ms_per_step", r.ms_per_step},
                      {"cpu_ms_per_step", r.cpu_ms_per_step}};
  if (std::isfinite(r.min_obstacle_clearance_m)) {  // the scenario has obstacles
    j["obstacle_violations"] = r.obstacle_violations;
    j["min_obstacle_clearance_m"] = r.min_obstacle_clearance_m;
  }
  return j;
}

}  // namespace tcf::motion
