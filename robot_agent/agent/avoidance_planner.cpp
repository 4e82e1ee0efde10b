#include "robot_agent/agent/avoidance_planner.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/motion/kinematics.hpp"
#include "common/motion/neighbourhood.hpp"

namespace tcf::agent {
namespace {
// Where a neighbour that cannot interact is parked (beyond any neighbour distance).
const Eigen::Vector2d kFarAway(1e7, 1e7);
// An idle robot yields to a working one this much closer than touching (the two inflated
// radii): more than ORCA's buffer and a differential drive's tracking error keep them
// apart (CrowdParams: (r_i + E + r_j) x 1.05), so a worker held off a waypoint next to an
// idle robot always triggers it.
constexpr double kYieldMarginM = 0.3;
// The least radius of a lost neighbour's disc (CrowdPlanner needs one > 0).
constexpr double kLeastLostRadiusM = 1e-3;
}  // namespace

double lost_reach_m(const Neighbour& lost, double own_body_radius_m, double own_planning_radius_m) {
  return std::max(lost.body_radius_m + own_body_radius_m,
                  own_planning_radius_m + kLeastLostRadiusM);
}

Eigen::Vector2d AvoidancePlanner::yield_velocity(const Observation& observation) const {
  const motion::RobotState& self = observation.self;
  const Neighbour* nearest = nullptr;
  double nearest_gap_m = kYieldMarginM;
  for (const Neighbour& n : observation.neighbours) {
    if (n.standing || n.lost) continue;
    const double reach = n.radius_m + params_.radius_m;
    if (std::abs(n.position_m.z() - self.position_m.z()) >= reach) continue;
    const double gap_m = (n.position_m - self.position_m).head<2>().norm() - reach;
    if (gap_m < nearest_gap_m) {  // ties: the first in the snapshot (the same order for every run)
      nearest_gap_m = gap_m;
      nearest = &n;
    }
  }
  if (!nearest) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d away = (self.position_m - nearest->position_m).head<2>();
  const double norm = away.norm();
  if (norm < 1e-9) return Eigen::Vector2d::Zero();
  return away * (params_.max_speed_mps / norm);
}

namespace {
double own_planning_radius_m(RobotType type, const RobotTypeParams& params,
                             motion::Planner planner) {
  motion::AgentParams agent;
  agent.planner = planner;
  agent.model = motion::model_for(type);
  agent.radius_m = params.radius_m;
  return motion::CrowdPlanner::planning_radius(agent, motion::CrowdParams{});
}
}  // namespace

AvoidancePlanner::AvoidancePlanner(RobotType type, const RobotTypeParams& params,
                                   motion::Planner planner, double time_horizon_s,
                                   std::vector<geometry::Polygon> obstacles)
    : type_(type),
      params_(params),
      planner_kind_(planner),
      time_horizon_s_(time_horizon_s),
      planning_radius_m_(own_planning_radius_m(type, params, planner)),
      obstacles_(std::move(obstacles)) {}

// The sim sends only robots this close (planar); ORCA must not look farther, or results
// would depend on the neighbourhood radius.
static_assert(motion::AgentParams{}.neighbor_dist_m <= motion::kNeighbourhoodRadiusM);

double AvoidancePlanner::neighbour_radius_m(const Neighbour& n) const {
  if (!n.lost) return n.radius_m;
  return lost_reach_m(n, params_.body_radius_m, planning_radius_m_) - planning_radius_m_;
}

int AvoidancePlanner::planner_id(const Neighbour& neighbour) {
  const auto it = neighbour_ids_.find(neighbour.id);
  if (it != neighbour_ids_.end()) return it->second;
  if (!free_ids_.empty()) {
    const int id = free_ids_.back();
    free_ids_.pop_back();
    crowd_->set_radius(id, neighbour_radius_m(neighbour));
    neighbour_ids_[neighbour.id] = id;
    slot_robot_[static_cast<std::size_t>(id)] = neighbour.id;
    return id;
  }
  motion::AgentParams agent;
  agent.planner = planner_kind_;
  agent.model = motion::KinematicModel::kHolonomic;  // only its position and velocity matter
  agent.radius_m = neighbour_radius_m(neighbour);
  agent.max_speed_mps = std::max(params_.max_speed_mps, 1e-3);
  agent.pref_speed_mps = agent.max_speed_mps;
  agent.time_horizon_s = time_horizon_s_;
  const int id = crowd_->add_agent(neighbour.position_m.head<2>(), agent, neighbour.yaw_rad);
  neighbour_ids_[neighbour.id] = id;
  seen_step_.resize(static_cast<std::size_t>(id) + 1, -1);
  slot_robot_.resize(static_cast<std::size_t>(id) + 1, -1);
  slot_robot_[static_cast<std::size_t>(id)] = neighbour.id;
  return id;
}

void AvoidancePlanner::release_unseen(long long step) {
  for (std::size_t id = 0; id < slot_robot_.size(); ++id) {
    if (slot_robot_[id] < 0 || seen_step_[id] == step) continue;
    crowd_->set_state(static_cast<int>(id), kFarAway, Eigen::Vector2d::Zero(), 0.0);
    neighbour_ids_.erase(slot_robot_[id]);
    slot_robot_[id] = -1;
    free_ids_.push_back(static_cast<int>(id));
  }
}

Eigen::Vector2d AvoidancePlanner::compute(const Observation& observation,
                                          const std::optional<motion::Waypoint>& target,
                                          bool idle) {
  const motion::RobotState& self = observation.self;
  if (!crowd_) {
    motion::CrowdParams crowd;
    crowd.dt_s = observation.dt_s;
    crowd_ = std::make_unique<motion::CrowdPlanner>(crowd);
    if (!obstacles_.empty()) {
      for (const geometry::Polygon& polygon : obstacles_) crowd_->add_obstacle(polygon);
      crowd_->process_obstacles();
    }
    motion::AgentParams agent;
    agent.planner = planner_kind_;
    agent.model = motion::model_for(type_);
    agent.radius_m = params_.radius_m;
    agent.max_speed_mps = params_.max_speed_mps;
    agent.pref_speed_mps = params_.max_speed_mps;
    agent.max_yaw_rate_radps = params_.max_yaw_rate_radps;
    agent.time_horizon_s = time_horizon_s_;
    self_ = crowd_->add_agent(self.position_m.head<2>(), agent, self.yaw_rad);
    seen_step_.assign(1, -1);
    slot_robot_.assign(1, -1);  // the robot itself, never freed
  }
  crowd_->set_state(self_, self.position_m.head<2>(), self.velocity_mps.head<2>(), self.yaw_rad);
  for (const Neighbour& n : observation.neighbours) {
    const int id = planner_id(n);
    seen_step_[static_cast<std::size_t>(id)] = observation.step;
    // A robot in view may be lost since the last step: its disc shrinks to its body.
    if (n.lost) crowd_->set_radius(id, neighbour_radius_m(n));
    // A lost robot stands still where the sim knows it exactly (a UAV landed): only the
    // bodies must not meet, so a UAV may hover above one to observe the task it had.
    const double reach =
        n.lost ? n.body_radius_m + params_.body_radius_m : n.radius_m + params_.radius_m;
    const bool can_meet = std::abs(n.position_m.z() - self.position_m.z()) < reach;
    if (can_meet) {
      crowd_->set_state(id, n.position_m.head<2>(), n.velocity_mps.head<2>(), n.yaw_rad);
    } else {
      crowd_->set_state(id, kFarAway, Eigen::Vector2d::Zero(), 0.0);
    }
  }
  release_unseen(observation.step);
  if (target) {
    crowd_->set_goal(self_, target->position_m.head<2>());
  } else {
    crowd_->set_preferred_velocity(self_,
                                   idle ? yield_velocity(observation) : Eigen::Vector2d::Zero());
  }
  return crowd_->compute_velocity(self_);
}

motion::ControlInput AvoidancePlanner::control_input() const {
  return crowd_->control_input(self_);
}

}  // namespace tcf::agent
