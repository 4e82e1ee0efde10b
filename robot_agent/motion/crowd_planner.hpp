#pragma once
// CrowdPlanner: the collision-avoidance facade (like RVO2's simulator). Add agents by id,
// give them goals (or preferred velocities), then per step
//   compute_velocities()  every agent's new velocity from the same snapshot (phase 1),
//   apply()               every agent moves by its kinematic model over dt (phase 2).
// A robot agent that only plans for itself calls set_state() for everyone it sees and
// compute_velocity(its id). Planners: the thesis's sampled RVO (rvo.hpp) or ORCA (orca.hpp),
// selectable per agent; neighbours come from a k-d tree.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/motion/kinematics.hpp"
#include "robot_agent/motion/kd_tree.hpp"
#include "robot_agent/motion/linear_program.hpp"
#include "robot_agent/motion/neighbor_lists.hpp"
#include "robot_agent/motion/obstacle_set.hpp"
#include "robot_agent/motion/rvo.hpp"

namespace tcf::motion {

enum class Planner { kRvo, kOrca };
const char* to_string(Planner planner);
std::optional<Planner> planner_from_string(const std::string& name);

/// Per-agent parameters.
struct AgentParams {
  Planner planner = Planner::kOrca;                   ///< collision avoidance method
  KinematicModel model = KinematicModel::kHolonomic;  ///< how apply() moves the agent
  double radius_m = 0.3;             ///< inflated radius R_i kept clear, > 0 (Table A.2)
  double max_speed_mps = 0.26;       ///< V_max, > 0
  double pref_speed_mps = 0.26;      ///< speed of the ideal velocity towards the goal, (0, V_max]
  double max_yaw_rate_radps = 1.82;  ///< omega_max (differential drive, quadcopter), > 0
  double neighbor_dist_m = 15.0;     ///< neighbours farther than this are ignored, > 0
  int max_neighbors = 10;            ///< at most this many nearest neighbours, >= 0
  double time_horizon_s = 10.0;      ///< ORCA tau, > 0
  double time_horizon_obst_s = 5.0;  ///< ORCA tau of static obstacles, > 0 (RVO2's Blocks and
                                     ///< Roadmap examples); edges within tau V_max + R count
  double goal_tolerance_m = 0.05;    ///< arrived when this close to the goal, > 0
  bool cooperative = true;           ///< false: keeps its preferred velocity, others avoid it fully
};

/// Parameters shared by all agents.
struct CrowdParams {
  double dt_s = 0.25;                  ///< time step Delta t, > 0 (Table A.18)
  int threads = 1;                     ///< threads of compute_velocities(), >= 1
  RvoParams rvo;                       ///< sampling of the thesis RVO
  int tree_rebuild_interval = 4;       ///< rebuild the k-d tree every this many computes, refit its
                                       ///< boxes in between (results identical), >= 1
  double neighbor_skin_m = 4.0;        ///< compute_velocities(): Verlet neighbour lists with this
                                       ///< skin (neighbor_lists.hpp; results identical for any
                                       ///< skin), >= 1e-3; 0: a k-d tree search every step
  double symmetry_bias_rad = 0.6;      ///< rotate the preferred velocity right (clockwise) by this
                                       ///< while on a collision course, [0, pi/4]; 0 disables
  double orca_buffer_ratio = 0.05;     ///< ORCA: soft half-planes use (r_i + r_j)(1 + this), >= 0
  double priority_skew = 0.1;          ///< ORCA: lower id takes 0.5 - this of a pair's avoidance,
                                       ///< the higher 0.5 + this, [0, 0.5)
  bool step_barrier = true;            ///< ORCA: hard one-step separation constraints (orca.hpp)
  double fallback_slack_mps = 0.1;     ///< ORCA: slack of the infeasible-case fallback, >= 0
  double ddr_tracking_error_m = 0.05;  ///< ORCA differential drive: lateral error bound E, > 0
  double blocked_goal_margin_m = 0.1;  ///< an agent whose goal is covered by a settled agent stops
                                       ///< once within this gap of it (leaves at twice the gap)
};

class CrowdPlanner {
 public:
  explicit CrowdPlanner(const CrowdParams& params = {});
  /// The radius an agent of `params` keeps clear in `crowd`: its radius plus, for an ORCA
  /// differential drive, its tracking error bound (it may be that far off the holonomic path).
  static double planning_radius(const AgentParams& params, const CrowdParams& crowd);
  ~CrowdPlanner();
  CrowdPlanner(const CrowdPlanner&) = delete;
  CrowdPlanner& operator=(const CrowdPlanner&) = delete;

  /// Adds an agent at rest; returns its id (0, 1, 2, ... in order of addition).
  int add_agent(const Eigen::Vector2d& position_m, const AgentParams& params, double yaw_rad = 0);
  int size() const { return static_cast<int>(pos_.size()); }
  /// Gives an agent another radius R_i (> 0), e.g. when an agent id is reused for another
  /// robot that came into view.
  void set_radius(int id, double radius_m);

  /// Drive towards a goal: ideal velocity of eq. A.4 at pref_speed, slowed to land on it.
  /// Within goal_tolerance the agent counts as arrived (kept while it stays within radius +
  /// tolerance); an agent whose goal it covers stops next to it. Standing on the goal it is
  /// anchored: an agent that wants the same spot avoids it without its help, so the anchored
  /// one is not pushed off.
  void set_goal(int id, const Eigen::Vector2d& goal_m);
  /// No goal: the preferred velocity is used as given (default zero).
  void set_preferred_velocity(int id, const Eigen::Vector2d& velocity_mps);
  /// Overwrites an agent's state (from a sensor or the sim).
  void set_state(int id, const Eigen::Vector2d& position_m, const Eigen::Vector2d& velocity_mps,
                 double yaw_rad);

  /// Static obstacles (RVO2's convention): a polygon with counter-clockwise vertices, or a
  /// line segment of 2 vertices. Returns the index of its first vertex. Takes effect at
  /// process_obstacles() (or the next compute, which processes what was added). Every ORCA
  /// agent keeps out of them with hard half-planes (orca_obstacle.hpp); an RVO agent's sampled
  /// velocity is projected onto the same half-planes.
  int add_obstacle(const std::vector<Eigen::Vector2d>& vertices_ccw);
  /// Builds the obstacle partition over everything added (a few ms for 1000 edges).
  void process_obstacles();
  /// Replaces every obstacle by `polygons` and processes them: for an agent that gets the
  /// polygons near it from a map each step (cost linear in their edges for a handful).
  void set_obstacles(const std::vector<std::vector<Eigen::Vector2d>>& polygons);
  void clear_obstacles() { obstacles_.clear(); }
  const ObstacleSet& obstacles() const { return obstacles_; }
  /// Can a disc of radius_m move from a to b without entering an obstacle (RVO2's
  /// queryVisibility; processed obstacles only)?
  bool visible(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius_m) const {
    return obstacles_.visible(a, b, radius_m);
  }

  /// Phase 1: new velocities of all agents from the current snapshot.
  void compute_velocities();
  /// Phase 1 for one agent only; returns its new velocity.
  Eigen::Vector2d compute_velocity(int id);
  /// Phase 2: every agent applies its control input over dt.
  void apply();

  /// The planner's collision-free velocity v_opt of the last compute.
  const Eigen::Vector2d& new_velocity(int id) const { return new_vel_[at(id)]; }
  /// The control input for new_velocity (eq. 4.24-4.25 for RVO; heading-constrained for ORCA).
  ControlInput control_input(int id) const;

  const Eigen::Vector2d& position(int id) const { return pos_[at(id)]; }
  const Eigen::Vector2d& velocity(int id) const { return vel_[at(id)]; }
  double yaw(int id) const { return yaw_[at(id)]; }
  /// At the goal, or stopped next to an agent settled on it (as of the last compute).
  bool arrived(int id) const { return arrived_[at(id)] != 0; }
  bool all_arrived() const;

 private:
  /// The snapshot of one agent that neighbours read (one cache line): position and velocity
  /// as of the last prepare(); the effective planning radius (R_i, plus the tracking error
  /// bound E for a differential-drive ORCA agent), fixed in add_agent(); the flags.
  struct Body {
    double x, y, vx, vy, radius;
    int flags;
  };
  static constexpr int kCooperative = 1, kAnchored = 2;
  static constexpr double kTiny = 1e-12;  ///< a squared speed or distance below it is zero
  /// Per-thread working storage of phase 1.
  struct Scratch {
    std::vector<KdTree::Neighbor> neighbors;
    std::vector<HalfPlane> lines, soft, lp3;
    std::vector<RvoNeighbor> rvo;
    std::vector<ObstacleSet::Neighbor> obstacle_near;  ///< edges in range, nearest first
    std::vector<HalfPlane> obstacle_lines;             ///< for the RVO projection
    std::vector<int> leaves;               ///< candidate k-d tree leaves of the current work item
    KdTree::Candidates candidates;         ///< their points
    std::vector<KdTree::Neighbor> sorted;  ///< a neighbour list by distance (grows to the
                                           ///< longest list once, then is reused)
  };
  /// Where compute_one() finds an agent's neighbours.
  enum class Search { kTree, kGathered, kLists };
  /// Inline: the steering calls position() and set_preferred_velocity() for every agent
  /// every step.
  std::size_t at(int id) const {
    if (id < 0 || id >= size()) throw_no_agent(id);
    return static_cast<std::size_t>(id);
  }
  [[noreturn]] static void throw_no_agent(int id);
  /// R_i as the planners keep it clear (Body::radius).
  double planning_radius(const AgentParams& params) const {
    return planning_radius(params, params_crowd_);
  }
  /// The snapshot of every agent (Body, goal states) for phase 1.
  void prepare();
  /// Rebuilds or refits the k-d tree on its schedule (compute_velocity's search).
  void update_tree();
  /// compute_velocities() by k-d tree leaves (neighbour_skin_m 0) or by neighbour lists.
  void compute_by_leaves();
  void compute_by_lists();
  /// Phase 1 for agent i; kGathered searches its neighbours among s.candidates only.
  void compute_one(std::size_t i, Scratch& s, Search search);
  Eigen::Vector2d preferred(std::size_t i) const;
  bool blocked(std::size_t i, const Scratch& s, int count) const;
  /// i is anchored on its goal and covers k's goal: k yields fully, i does not yield to k.
  bool holds_goal_against(std::size_t i, std::size_t k) const;
  bool on_collision_course(std::size_t i, const Eigen::Vector2d& pref, const Scratch& s,
                           int count) const;
  /// ORCA velocity of agent i. With `in_strip` (differential drive) also the velocity that
  /// keeps the heading strip, solved over the same half-planes plus the strip's two.
  Eigen::Vector2d orca(std::size_t i, const Eigen::Vector2d& pref, Scratch& s, int count,
                       Eigen::Vector2d* in_strip) const;
  Eigen::Vector2d rvo(std::size_t i, const Eigen::Vector2d& pref, Scratch& s, int count) const;
  /// The velocity nearest `v` that keeps the obstacle half-planes of agent i.
  Eigen::Vector2d keep_off_obstacles(std::size_t i, const Eigen::Vector2d& v, Scratch& s) const;
  bool anchored(std::size_t i) const { return (body_[i].flags & kAnchored) != 0; }
  bool cooperative(std::size_t i) const { return (body_[i].flags & kCooperative) != 0; }

  CrowdParams params_crowd_;
  std::vector<AgentParams> params_;
  std::vector<Eigen::Vector2d> pos_, vel_, goal_, pref_, new_vel_, heading_vel_;
  std::vector<double> yaw_;
  std::vector<char> has_goal_, at_goal_, settled_, blocked_, arrived_;
  double bias_cos_ = 1.0, bias_sin_ = 0.0;
  long computes_ = 0;       ///< calls of prepare(), for the tree rebuild schedule
  bool tree_stale_ = true;  ///< not maintained since the last compute (the lists' step)
  KdTree tree_;
  std::optional<NeighborLists> lists_;
  /// Up to this many agents the lists are rebuilt by all pairs (one thread), more by a tree
  /// query per agent (in parallel).
  static constexpr int kAllPairsLists = 256;
  std::vector<double> list_radius_;  ///< neighbour distance of each agent, for the rebuild
  ObstacleSet obstacles_;
  std::vector<Body> body_;  ///< radius set by add_agent(), the rest by prepare()
  std::vector<Scratch> scratch_;
  std::unique_ptr<class WorkerPool> pool_;
};

}  // namespace tcf::motion
