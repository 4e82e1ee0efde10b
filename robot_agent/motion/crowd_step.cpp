// CrowdPlanner, per-agent part of phase 1 (velocity selection) and phase 2 (apply).
#include <algorithm>
#include <cmath>

#include "robot_agent/motion/crowd_planner.hpp"
#include "robot_agent/motion/orca.hpp"

namespace tcf::motion {

namespace {
constexpr double kTiny = 1e-12;

Eigen::Vector2d clamp_speed(const Eigen::Vector2d& v, double max_speed) {
  const double s2 = v.squaredNorm();
  return s2 > max_speed * max_speed ? Eigen::Vector2d(v * (max_speed / std::sqrt(s2))) : v;
}

}  // namespace

void CrowdPlanner::compute_one(std::size_t i, Scratch& s) {
  const AgentParams& a = params_[i];
  Eigen::Vector2d pref = preferred(i);
  if (!a.cooperative) {
    new_vel_[i] = heading_vel_[i] = clamp_speed(pref, a.max_speed_mps);
    arrived_[i] = !has_goal_[i] || at_goal_[i];
    return;
  }
  const int count = a.max_neighbors > 0
                        ? tree_.nearest(pos_[i], static_cast<int>(i), a.neighbor_dist_m,
                                        a.max_neighbors, s.neighbors.data())
                        : 0;
  bool arrived = !has_goal_[i] || settled_[i];  // settled: at the goal, with hysteresis
  const bool is_blocked = !arrived && blocked(i, s, count);
  if (is_blocked) {
    arrived = true;
    pref.setZero();
  }
  blocked_[i] = is_blocked ? 1 : 0;
  arrived_[i] = arrived;
  if (count == 0) {
    new_vel_[i] = heading_vel_[i] = clamp_speed(pref, a.max_speed_mps);
    return;
  }
  if (params_crowd_.symmetry_bias_rad > 0.0 && pref.squaredNorm() > kTiny &&
      on_collision_course(i, pref, s, count)) {
    pref = Eigen::Vector2d(bias_cos_ * pref.x() + bias_sin_ * pref.y(),
                           -bias_sin_ * pref.x() + bias_cos_ * pref.y());  // keep right
  }
  if (a.planner == Planner::kRvo) {
    new_vel_[i] = heading_vel_[i] = rvo(i, pref, s, count);
  } else if (a.model == KinematicModel::kDifferentialDrive) {
    heading_vel_[i] = orca(i, pref, s, count, false);
    new_vel_[i] = orca(i, pref, s, count, true);
  } else {
    new_vel_[i] = heading_vel_[i] = orca(i, pref, s, count, false);
  }
}

bool CrowdPlanner::holds_goal_against(std::size_t i, std::size_t k) const {
  if (!anchored_[i] || anchored_[k] || !has_goal_[k]) return false;
  const double r = radius_[i] + radius_[k];
  return (goal_[k] - pos_[i]).squaredNorm() < r * r;  // i stands where k wants to be
}

bool CrowdPlanner::blocked(std::size_t i, const Scratch& s, int count) const {
  // The goal is occupied by a settled neighbour and we are next to it: stop there.
  for (int n = 0; n < count; ++n) {
    const auto k = static_cast<std::size_t>(s.neighbors[static_cast<std::size_t>(n)].index);
    if (!settled_[k]) continue;
    const double r = params_[i].radius_m + params_[k].radius_m;
    const double margin = params_crowd_.blocked_goal_margin_m * (blocked_[i] ? 2.0 : 1.0);
    if ((goal_[i] - pos_[k]).norm() < r && (pos_[i] - pos_[k]).norm() <= r + margin) {
      return true;
    }
  }
  return false;
}

bool CrowdPlanner::on_collision_course(std::size_t i, const Eigen::Vector2d& pref, const Scratch& s,
                                       int count) const {
  // Would the preferred velocity hit a neighbour (within the neighbour distance) that keeps
  // its current velocity? No time limit: agents that ORCA has slowed to a stop in a
  // symmetric standoff must still see the conflict.
  for (int n = 0; n < count; ++n) {
    const auto k = static_cast<std::size_t>(s.neighbors[static_cast<std::size_t>(n)].index);
    const Eigen::Vector2d p = pos_[k] - pos_[i];
    const Eigen::Vector2d w = pref - vel_[k];
    const double along = p.dot(w);
    const double w_sq = w.squaredNorm();
    if (along <= 0.0) continue;  // moving apart
    const double r = (radius_[i] + radius_[k]) * (1.0 + params_crowd_.orca_buffer_ratio) + 1e-6;
    if (p.squaredNorm() * w_sq - along * along < r * r * w_sq) return true;  // miss < r
  }
  return false;
}

Eigen::Vector2d CrowdPlanner::orca(std::size_t i, const Eigen::Vector2d& pref, Scratch& s,
                                   int count, bool heading_strip) const {
  const AgentParams& a = params_[i];
  const double dt = params_crowd_.dt_s;
  s.lines.clear();
  s.soft.clear();
  if (heading_strip) {
    // Differential drive: the robot moves (v . h) h, so |v . n| dt <= E keeps it within E of
    // the holonomic path; the strip |v . n| <= E / dt is kept as two hard half-planes.
    const Eigen::Vector2d h(std::cos(yaw_[i]), std::sin(yaw_[i]));
    const Eigen::Vector2d n(-h.y(), h.x());
    const double c = params_crowd_.ddr_tracking_error_m / dt;
    s.lines.push_back({c * n, -h});
    s.lines.push_back({-c * n, h});
  }
  const double inv_tau = 1.0 / a.time_horizon_s;
  const double inv_dt = 1.0 / dt;
  const double r_i = radius_[i];
  const double barrier_reach = 2.0 * dt * (a.max_speed_mps + a.max_speed_mps);
  for (int n = 0; n < count; ++n) {
    const auto k = static_cast<std::size_t>(s.neighbors[static_cast<std::size_t>(n)].index);
    const Eigen::Vector2d rel = pos_[k] - pos_[i];
    const double r = r_i + radius_[k];
    // An agent anchored on a goal that the other one also wants holds it: the other takes
    // all of the avoidance (and then stops next to it), the anchored one keeps only its
    // barrier, so it is not pushed off its goal.
    const bool k_settled_for_i = holds_goal_against(k, i);
    const bool i_settled_for_k = holds_goal_against(i, k) && cooperative_[k];
    const bool cooperative = cooperative_[k] != 0 && !k_settled_for_i;
    // Right of way by id breaks symmetric standoffs: the lower id takes less of the
    // avoidance (responsibilities of a pair still add up to 1).
    const double responsibility =
        cooperative ? 0.5 + (i < k ? -1.0 : 1.0) * params_crowd_.priority_skew : 1.0;
    if (params_crowd_.step_barrier && s.neighbors[static_cast<std::size_t>(n)].dist_sq <
                                          (r + barrier_reach) * (r + barrier_reach)) {
      HalfPlane barrier;
      if (step_barrier(rel, r, vel_[k], cooperative, 1.0 - responsibility, dt, a.max_speed_mps,
                       barrier)) {
        s.lines.push_back(barrier);
      }
    }
    if (i_settled_for_k) continue;
    OrcaNeighbor nb;
    nb.relative_position_m = rel;
    nb.relative_velocity_mps = vel_[i] - vel_[k];
    nb.combined_radius_m = r * (1.0 + params_crowd_.orca_buffer_ratio);
    nb.responsibility = responsibility;
    s.soft.push_back(orca_half_plane(nb, vel_[i], inv_tau, inv_dt));
  }
  const std::size_t hard = s.lines.size();
  s.lines.insert(s.lines.end(), s.soft.begin(), s.soft.end());
  return solve_velocity(s.lines, hard, a.max_speed_mps, pref, params_crowd_.fallback_slack_mps,
                        s.lp3);
}

Eigen::Vector2d CrowdPlanner::rvo(std::size_t i, const Eigen::Vector2d& pref, Scratch& s,
                                  int count) const {
  s.rvo.clear();
  for (int n = 0; n < count; ++n) {
    const auto k = static_cast<std::size_t>(s.neighbors[static_cast<std::size_t>(n)].index);
    RvoNeighbor nb;
    nb.relative_position_m = pos_[k] - pos_[i];
    if (holds_goal_against(i, k) && cooperative_[k]) continue;  // k avoids i (see orca())
    const bool reciprocal = cooperative_[k] && !holds_goal_against(k, i);
    nb.apex_mps = reciprocal ? Eigen::Vector2d(0.5 * (vel_[i] + vel_[k])) : vel_[k];
    nb.combined_radius_m = radius_[i] + radius_[k];  // VO^8 = 2 R_i
    s.rvo.push_back(nb);
  }
  return rvo_velocity(pref, params_[i].max_speed_mps, s.rvo, params_crowd_.rvo).velocity_mps;
}

ControlInput CrowdPlanner::control_input(int id) const {
  const std::size_t i = at(id);
  const AgentParams& a = params_[i];
  KinematicLimits limits;
  limits.max_speed_mps = a.max_speed_mps;
  limits.max_yaw_rate_radps = a.max_yaw_rate_radps;
  RobotState state;
  state.position_m << pos_[i], 0.0;
  state.yaw_rad = yaw_[i];
  switch (a.model) {
    case KinematicModel::kHolonomic:
      return holonomic_control(new_vel_[i], limits);
    case KinematicModel::kQuadcopter:
      return quadcopter_control(state, new_vel_[i], 0.0, std::nullopt, limits);
    case KinematicModel::kDifferentialDrive:
      break;
  }
  if (a.planner == Planner::kRvo || !a.cooperative) {
    return diff_drive_control(state, new_vel_[i], limits);  // eq. 4.24-4.25
  }
  // ORCA adaptation: drive the projection on the heading, turn towards the holonomic
  // ORCA velocity (eq. 4.24 with phi_t from it).
  ControlInput in;
  const Eigen::Vector2d h(std::cos(yaw_[i]), std::sin(yaw_[i]));
  in.forward_mps = std::clamp(new_vel_[i].dot(h), -a.max_speed_mps, a.max_speed_mps);
  const Eigen::Vector2d& target = heading_vel_[i];
  if (target.squaredNorm() > kTiny) {
    const double dphi = std::atan2(target.y(), target.x()) - yaw_[i];
    in.yaw_rate_radps = a.max_yaw_rate_radps * std::sin(dphi);
  }
  return in;
}

void CrowdPlanner::apply() {
  const double dt = params_crowd_.dt_s;
  for (int id = 0; id < size(); ++id) {
    const std::size_t i = at(id);
    if (params_[i].model == KinematicModel::kHolonomic) {  // eq. A.21-A.22, without the detour
      vel_[i] = clamp_speed(new_vel_[i], params_[i].max_speed_mps);
      pos_[i] += vel_[i] * dt;
      continue;
    }
    RobotState state;
    state.position_m << pos_[i], 0.0;
    state.yaw_rad = yaw_[i];
    const RobotState next = integrate(params_[i].model, state, control_input(id), dt);
    pos_[i] = next.position_m.head<2>();
    vel_[i] = next.velocity_mps.head<2>();
    yaw_[i] = next.yaw_rad;
  }
}

}  // namespace tcf::motion
