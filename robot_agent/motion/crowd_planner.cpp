#include "robot_agent/motion/crowd_planner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "robot_agent/motion/orca.hpp"
#include "robot_agent/motion/worker_pool.hpp"

namespace tcf::motion {

namespace {
constexpr int kChunk = 64;          // agents per work item of the parallel loop
constexpr double kAnchor_m = 1e-3;  // this close to its goal an agent counts as anchored
}  // namespace

const char* to_string(Planner planner) { return planner == Planner::kRvo ? "rvo" : "orca"; }

std::optional<Planner> planner_from_string(const std::string& name) {
  if (name == "rvo") return Planner::kRvo;
  if (name == "orca") return Planner::kOrca;
  return std::nullopt;
}

CrowdPlanner::CrowdPlanner(const CrowdParams& params)
    : params_crowd_(params),
      scratch_(static_cast<std::size_t>(std::max(1, params.threads))),
      pool_(std::make_unique<WorkerPool>(std::max(1, params.threads))) {
  if (!(params.dt_s > 0.0)) throw std::invalid_argument("CrowdParams: dt_s must be > 0");
  if (!(params.neighbor_skin_m == 0.0 || params.neighbor_skin_m >= 1e-3)) {
    throw std::invalid_argument("CrowdParams: neighbor_skin_m must be 0 or >= 0.001");
  }
  if (params.neighbor_skin_m != 0.0) lists_.emplace(params.neighbor_skin_m);
  bias_cos_ = std::cos(params.symmetry_bias_rad);
  bias_sin_ = std::sin(params.symmetry_bias_rad);
}

CrowdPlanner::~CrowdPlanner() = default;

double CrowdPlanner::planning_radius(const AgentParams& params, const CrowdParams& crowd) {
  const bool ddr =
      params.planner == Planner::kOrca && params.model == KinematicModel::kDifferentialDrive;
  return params.radius_m + (ddr ? crowd.ddr_tracking_error_m : 0.0);
}

void CrowdPlanner::throw_no_agent(int id) {
  throw std::out_of_range("CrowdPlanner: no agent " + std::to_string(id));
}

void CrowdPlanner::set_radius(int id, double radius_m) {
  if (!(radius_m > 0.0)) throw std::invalid_argument("CrowdPlanner::set_radius: radius <= 0");
  const std::size_t i = at(id);
  params_[i].radius_m = radius_m;
  body_[i].radius = planning_radius(params_[i]);
}

int CrowdPlanner::add_agent(const Eigen::Vector2d& position_m, const AgentParams& params,
                            double yaw_rad) {
  if (!(params.radius_m > 0.0 && params.max_speed_mps > 0.0 && params.time_horizon_s > 0.0 &&
        params.time_horizon_obst_s > 0.0 && params.neighbor_dist_m > 0.0 &&
        params.max_neighbors >= 0 && params.goal_tolerance_m > 0.0)) {
    throw std::invalid_argument("CrowdPlanner::add_agent: parameter out of range");
  }
  params_.push_back(params);
  pos_.push_back(position_m);
  vel_.emplace_back(0.0, 0.0);
  goal_.push_back(position_m);
  pref_.emplace_back(0.0, 0.0);
  new_vel_.emplace_back(0.0, 0.0);
  heading_vel_.emplace_back(0.0, 0.0);
  yaw_.push_back(yaw_rad);
  Body body{};
  body.radius = planning_radius(params);
  body.flags = params.cooperative ? kCooperative : 0;
  body_.push_back(body);
  has_goal_.push_back(0);
  at_goal_.push_back(0);
  settled_.push_back(0);
  blocked_.push_back(0);
  arrived_.push_back(1);
  // Scratch buffers are sized once here, never inside the step.
  const auto k = static_cast<std::size_t>(params.max_neighbors);
  for (Scratch& s : scratch_) {
    s.neighbors.resize(std::max(s.neighbors.size(), k));
    s.lines.resize(std::max(s.lines.size(), 2 * k + 2));
    s.soft.resize(std::max(s.soft.size(), k));
    s.lp3.reserve(2 * k + 2);
  }
  return size() - 1;
}

int CrowdPlanner::add_obstacle(const std::vector<Eigen::Vector2d>& vertices_ccw) {
  return obstacles_.add(vertices_ccw);
}

void CrowdPlanner::process_obstacles() { obstacles_.process(); }

void CrowdPlanner::set_obstacles(const std::vector<std::vector<Eigen::Vector2d>>& polygons) {
  obstacles_.clear();
  for (const auto& polygon : polygons) obstacles_.add(polygon);
  obstacles_.process();
}

void CrowdPlanner::set_goal(int id, const Eigen::Vector2d& goal_m) {
  goal_[at(id)] = goal_m;
  has_goal_[at(id)] = 1;
  arrived_[at(id)] = 0;
  blocked_[at(id)] = 0;
}

void CrowdPlanner::set_preferred_velocity(int id, const Eigen::Vector2d& velocity_mps) {
  pref_[at(id)] = velocity_mps;
  has_goal_[at(id)] = 0;
}

void CrowdPlanner::set_state(int id, const Eigen::Vector2d& position_m,
                             const Eigen::Vector2d& velocity_mps, double yaw_rad) {
  pos_[at(id)] = position_m;
  vel_[at(id)] = velocity_mps;
  yaw_[at(id)] = yaw_rad;
}

bool CrowdPlanner::all_arrived() const {
  return std::all_of(arrived_.begin(), arrived_.end(), [](char a) { return a != 0; });
}

void CrowdPlanner::update_tree() {
  // computes_ was counted by prepare(): the same schedule as when prepare() did this.
  const int interval = std::max(1, params_crowd_.tree_rebuild_interval);
  if (tree_stale_ || tree_.size() != pos_.size() || (computes_ - 1) % interval == 0) {
    tree_.build(pos_);
  } else {
    tree_.refit(pos_);
  }
  tree_stale_ = false;
}

void CrowdPlanner::prepare() {
  if (obstacles_.dirty()) obstacles_.process();
  ++computes_;
  for (std::size_t i = 0; i < pos_.size(); ++i) {
    at_goal_[i] = has_goal_[i] && (goal_[i] - pos_[i]).squaredNorm() <=
                                      params_[i].goal_tolerance_m * params_[i].goal_tolerance_m;
    // Settled: at the goal, or arrived before and pushed off it by less than its radius.
    const double band = params_[i].radius_m + params_[i].goal_tolerance_m;
    const double dist_sq = (goal_[i] - pos_[i]).squaredNorm();
    settled_[i] =
        at_goal_[i] || (has_goal_[i] && arrived_[i] && !blocked_[i] && dist_sq <= band * band);
    // Anchored: standing on the goal itself. Passers-by avoid it like a static obstacle.
    const bool is_cooperative = params_[i].cooperative;
    const bool is_anchored = has_goal_[i] && is_cooperative && dist_sq <= kAnchor_m * kAnchor_m;
    Body& b = body_[i];
    b.x = pos_[i].x();
    b.y = pos_[i].y();
    b.vx = vel_[i].x();
    b.vy = vel_[i].y();
    b.flags = (is_cooperative ? kCooperative : 0) | (is_anchored ? kAnchored : 0);
  }
}

void CrowdPlanner::compute_velocities() {
  prepare();
  if (lists_) {
    compute_by_lists();
  } else {
    update_tree();
    compute_by_leaves();
  }
}

void CrowdPlanner::compute_by_leaves() {
  // Work items are k-d tree leaves: their agents are neighbours of each other, so they share
  // one search for the leaves they can see (KdTree::leaf_candidates).
  const std::vector<int>& order = tree_.order();
  pool_->parallel_for(
      tree_.leaf_count(), kChunk / KdTree::kLeafSize, [&](int begin, int end, int thread) {
        Scratch& s = scratch_[static_cast<std::size_t>(thread)];
        for (int l = begin; l < end; ++l) {
          const auto [first, last] = tree_.leaf_slots(l);
          double reach = 0.0;
          for (int k = first; k < last; ++k) {
            reach = std::max(reach,
                             params_[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])]
                                 .neighbor_dist_m);
          }
          tree_.leaf_candidates(l, reach, s.leaves);
          tree_.gather(s.leaves, s.candidates);
          for (int k = first; k < last; ++k) {
            compute_one(static_cast<std::size_t>(order[static_cast<std::size_t>(k)]), s,
                        Search::kGathered);
          }
        }
      });
}

void CrowdPlanner::compute_by_lists() {
  const int n = size();
  if (lists_->stale(pos_)) {
    lists_->begin_rebuild(pos_);
    if (n <= kAllPairsLists) {
      list_radius_.resize(pos_.size());
      for (std::size_t i = 0; i < pos_.size(); ++i) list_radius_[i] = params_[i].neighbor_dist_m;
      lists_->rebuild_all_pairs(pos_, list_radius_);
    } else {
      // The tree is needed only here; its order does not matter to the lists' queries.
      tree_.build(pos_);
      pool_->parallel_for(n, kChunk, [&](int begin, int end, int) {
        for (int i = begin; i < end; ++i) {
          lists_->rebuild(i, tree_, pos_, params_[static_cast<std::size_t>(i)].neighbor_dist_m);
        }
      });
    }
  }
  tree_stale_ = true;  // positions move on; compute_velocity() rebuilds it first
  pool_->parallel_for(n, kChunk, [&](int begin, int end, int thread) {
    Scratch& s = scratch_[static_cast<std::size_t>(thread)];
    for (int i = begin; i < end; ++i) compute_one(static_cast<std::size_t>(i), s, Search::kLists);
  });
}

Eigen::Vector2d CrowdPlanner::compute_velocity(int id) {
  prepare();
  update_tree();
  compute_one(at(id), scratch_[0], Search::kTree);
  return new_vel_[at(id)];
}

Eigen::Vector2d CrowdPlanner::preferred(std::size_t i) const {
  if (!has_goal_[i]) return pref_[i];
  // A differential-drive robot stops once it has arrived: creeping onto the exact point
  // would mean turning on the spot.
  if (settled_[i] && params_[i].model == KinematicModel::kDifferentialDrive) return {0.0, 0.0};
  const Eigen::Vector2d d = goal_[i] - pos_[i];
  const double dist = d.norm();
  if (dist <= kTiny) return Eigen::Vector2d::Zero();
  // eq. A.4 at the preferred speed, slowed so the last step lands on the goal.
  const double speed = std::min(params_[i].pref_speed_mps, dist / params_crowd_.dt_s);
  return d * (speed / dist);
}

}  // namespace tcf::motion
