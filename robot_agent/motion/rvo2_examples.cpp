#include "robot_agent/motion/rvo2_examples.hpp"

#include <cmath>
#include <numbers>

#include "common/core/rng.hpp"
#include "robot_agent/motion/roadmap.hpp"

namespace tcf::motion {

namespace {

constexpr double kRadius_m = 2.0;
constexpr double kReach_m = 20.0;      // reachedGoal: |p - goal|^2 > 400 is not there yet
constexpr double kPerturb_mps = 1e-4;  // the examples' symmetry-breaking perturbation

// The four obstacles of both examples, counter-clockwise.
std::vector<std::vector<Eigen::Vector2d>> four_blocks() {
  return {{{-10, 40}, {-40, 40}, {-40, 10}, {-10, 10}},
          {{10, 40}, {10, 10}, {40, 10}, {40, 40}},
          {{10, -40}, {40, -40}, {40, -10}, {10, -10}},
          {{-10, -40}, {-10, -10}, {-40, -10}, {-40, -40}}};
}

// The 100 agents in the examples' order: for i, j in 0..4 one agent in each corner block, its
// goal the opposite corner.
CrowdScenario corner_agents(const std::string& name, Planner planner) {
  CrowdScenario s;
  s.name = name;
  s.crowd.dt_s = 0.25;
  s.obstacles = four_blocks();
  s.reach_radius_m = kReach_m;
  s.default_steps_max = 20000;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      const double a = 55.0 + 10.0 * i, b = 55.0 + 10.0 * j;
      const Eigen::Vector2d starts[4] = {{a, b}, {-a, b}, {a, -b}, {-a, -b}};
      for (const Eigen::Vector2d& start : starts) {
        CrowdAgentSpec agent;
        agent.start_m = start;
        agent.goal_m = Eigen::Vector2d(start.x() > 0 ? -75.0 : 75.0, start.y() > 0 ? -75.0 : 75.0);
        agent.body_radius_m = kRadius_m;
        agent.params.planner = planner;
        agent.params.radius_m = kRadius_m;
        agent.params.max_speed_mps = 2.0;
        agent.params.pref_speed_mps = 1.0;
        agent.params.neighbor_dist_m = 15.0;
        agent.params.max_neighbors = 10;
        agent.params.time_horizon_s = 5.0;
        agent.params.time_horizon_obst_s = 5.0;
        agent.params.goal_tolerance_m = kReach_m;
        s.agents.push_back(agent);
      }
    }
  }
  return s;
}

// Unit vector along d, or d itself if shorter than 1 (Blocks' setPreferredVelocities).
Eigen::Vector2d unit_or_short(const Eigen::Vector2d& d) {
  return d.squaredNorm() > 1.0 ? Eigen::Vector2d(d.normalized()) : d;
}

class ExampleSteering : public CrowdSteering {
 public:
  ExampleSteering(std::vector<Eigen::Vector2d> goals, bool roadmap, std::uint64_t seed)
      : goals_(std::move(goals)), use_roadmap_(roadmap), rng_(seed) {}

  void start(const CrowdPlanner& planner) override {
    if (!use_roadmap_) return;
    // Roadmap example: the four goals, then four vertices 2 m off each obstacle's corners.
    std::vector<Eigen::Vector2d> v = {{-75, -75}, {75, -75}, {-75, 75}, {75, 75}};
    for (const double x : {-42.0, -8.0, 8.0, 42.0}) {
      for (const double y : {-42.0, -8.0, 8.0, 42.0}) v.emplace_back(x, y);
    }
    roadmap_ = std::make_unique<Roadmap>(std::move(v), std::vector<int>{0, 1, 2, 3},
                                         planner.obstacles(), kRadius_m);
    for (const Eigen::Vector2d& g : goals_) {
      for (int k = 0; k < 4; ++k) {
        if (roadmap_->vertex(k) == g) goal_vertex_.push_back(k);
      }
    }
  }

  void steer(CrowdPlanner& planner) override {
    for (int i = 0; i < planner.size(); ++i) {
      Eigen::Vector2d pref =
          use_roadmap_ ? towards_roadmap(planner, i)
                       : unit_or_short(goals_[static_cast<std::size_t>(i)] - planner.position(i));
      const double angle = 2.0 * std::numbers::pi * uniform01(rng_);
      const double dist = kPerturb_mps * uniform01(rng_);
      pref += dist * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      planner.set_preferred_velocity(i, pref);
    }
  }

 private:
  Eigen::Vector2d towards_roadmap(const CrowdPlanner& planner, int i) const {
    const Eigen::Vector2d& p = planner.position(i);
    const int goal = goal_vertex_[static_cast<std::size_t>(i)];
    const int next = roadmap_->next_vertex(p, goal, planner.obstacles(), kRadius_m);
    if (next < 0)
      return Eigen::Vector2d::Zero();  // nothing visible (the example: "should not
                                       // happen")
    const Eigen::Vector2d d = roadmap_->vertex(next) - p;
    if (d.squaredNorm() == 0.0) {
      return next == goal ? Eigen::Vector2d::Zero()
                          : Eigen::Vector2d((roadmap_->vertex(goal) - p).normalized());
    }
    return d.normalized();
  }

  std::vector<Eigen::Vector2d> goals_;
  bool use_roadmap_;
  Rng rng_;
  std::unique_ptr<Roadmap> roadmap_;
  std::vector<int> goal_vertex_;
};

CrowdScenario with_steering(CrowdScenario s, bool roadmap) {
  std::vector<Eigen::Vector2d> goals;
  for (const CrowdAgentSpec& a : s.agents) goals.push_back(a.goal_m);
  s.make_steering = [goals, roadmap](std::uint64_t seed) -> std::unique_ptr<CrowdSteering> {
    return std::make_unique<ExampleSteering>(goals, roadmap, seed);
  };
  return s;
}

}  // namespace

CrowdScenario blocks_scenario(Planner planner) {
  return with_steering(corner_agents("blocks", planner), false);
}

CrowdScenario roadmap_scenario(Planner planner) {
  return with_steering(corner_agents("roadmap", planner), true);
}

}  // namespace tcf::motion
