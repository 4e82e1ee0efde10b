#pragma once
// Crowd scenarios without DDS (the circle benchmark, thesis Tables A.17 and A.22) and a
// runner that steps a CrowdPlanner and measures arrival, separation and time per step.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "robot_agent/motion/crowd_planner.hpp"

namespace tcf::motion {

/// One agent of a scenario.
struct CrowdAgentSpec {
  Eigen::Vector2d start_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal_m = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;
  double body_radius_m = 0.16;  ///< physical radius: closer than the sum of two is a collision
  AgentParams params;
};

/// Sets the agents' preferred velocities every step instead of CrowdPlanner::set_goal (the
/// RVO2 examples' own steering).
class CrowdSteering {
 public:
  virtual ~CrowdSteering() = default;
  /// Once, after the agents and the obstacles (processed) are in the planner.
  virtual void start(const CrowdPlanner& planner) = 0;
  /// Before every compute: set_preferred_velocity() for every agent.
  virtual void steer(CrowdPlanner& planner) = 0;
};

struct CrowdScenario {
  std::string name;
  CrowdParams crowd;
  std::vector<CrowdAgentSpec> agents;
  int default_steps_max = 10000;  ///< a run stops here if not everyone arrived
  /// Static obstacles: counter-clockwise polygons or 2-vertex segments (RVO2's convention).
  std::vector<std::vector<Eigen::Vector2d>> obstacles;
  /// Empty: every agent drives to its goal (set_goal) and arrives by its goal tolerance.
  /// Else the steering sets preferred velocities and an agent has arrived within
  /// reach_radius_m of its goal.
  std::function<std::unique_ptr<CrowdSteering>(std::uint64_t seed)> make_steering;
  double reach_radius_m = 0.0;
  std::uint64_t seed = 1;  ///< of the steering's tcf::Rng
};

/// Names accepted by make_crowd_scenario.
std::vector<std::string> crowd_scenario_names();

/// The classic circle: n agents evenly on a circle of radius 0.8 n m swap to antipodal
/// points; radius 1.5 m, V_max 2 m/s, preferred speed 1 m/s, neighbour distance 15 m,
/// 10 neighbours, tau 10 s, dt 0.25 s; arrived within 1.5 m of the goal. n >= 2.
CrowdScenario circle_scenario(int n, Planner planner);

/// Table A.17 scenario 1..3 with Table A.18 parameters (R = 0.21 m, V_max = 0.26 m/s,
/// dt = 0.25 s, body radius 0.16 m), holonomic robots (eq. A.21-A.22), every robot a
/// neighbour of every other.
CrowdScenario table_a17_scenario(int which, Planner planner);

/// Table A.22 scenario 1..3: two Wafflebots (Table A.2 types beta/epsilon/tau: R = 0.3 m,
/// V_max = 0.26 m/s, omega_max = 1.82 rad/s, body 0.16 m) with the differential-drive model,
/// dt = 0.25 s, starting with their heading towards the goal.
CrowdScenario table_a22_scenario(int which, Planner planner);

/// By name: "circle" (uses n), "table-a17-1..3", "table-a22-1..3", "blocks", "roadmap"
/// (rvo2_examples.hpp). Throws InputError.
CrowdScenario make_crowd_scenario(const std::string& name, int n, Planner planner);

struct CrowdRunOptions {
  int steps_max = -1;    ///< < 0: the scenario's default_steps_max
  int threads = 1;       ///< CrowdParams::threads override, >= 1
  int settle_steps = 0;  ///< after everyone arrived, keep stepping this many steps
  bool record = false;   ///< keep every agent's position at every step
};

struct CrowdRunResult {
  std::string scenario;
  std::string planner;
  int agents = 0;
  int steps = 0;  ///< steps until every agent arrived (or steps_max)
  bool all_arrived = false;
  int collisions = 0;             ///< (step, pair) events closer than the two body radii
  double min_separation_m = 0.0;  ///< smallest centre distance of any pair at any step
  int obstacle_violations = 0;    ///< (step, agent, obstacle) events: centre closer than the
                                  ///< body radius (less 1e-6 m) to an obstacle, or inside it
  double min_obstacle_clearance_m = 0.0;  ///< smallest distance to an obstacle less the body
                                          ///< radius, at any step (with obstacles only)
  double max_goal_error_m = 0.0;          ///< largest final distance to the goal
  double settle_motion_m = 0.0;           ///< largest displacement of an agent during settle_steps
  double ms_per_step = 0.0;               ///< mean wall time of compute + apply over the run
  double cpu_ms_per_step = 0.0;           ///< mean process CPU time of the same (all threads)
  int threads = 1;
  std::vector<int> arrival_step;  ///< first step each agent counted as arrived (-1: never)
  std::vector<std::vector<Eigen::Vector2d>> trajectory;  ///< [step][agent], if recorded
};

CrowdRunResult run_crowd(const CrowdScenario& scenario, const CrowdRunOptions& options = {});

/// What `tcf crowd` and bench_motion_crowd print of a run: every field but the per-agent
/// arrival steps and the trajectory.
nlohmann::json to_json(const CrowdRunResult& result);

}  // namespace tcf::motion
