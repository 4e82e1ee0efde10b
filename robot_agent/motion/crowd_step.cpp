// CrowdPlanner, per-agent part of phase 1 (velocity selection) and phase 2 (apply).
#include <algorithm>
#include <cmath>

#include "robot_agent/motion/crowd_planner.hpp"
#include "robot_agent/motion/orca.hpp"
#include "robot_agent/motion/orca_obstacle.hpp"

namespace tcf::motion {

namespace {
Eigen::Vector2d clamp_speed(const Eigen::Vector2d& v, double max_speed) {
  const double s2 = v.squaredNorm();
  return s2 > max_speed * max_speed ? Eigen::Vector2d(v * (max_speed / std::sqrt(s2))) : v;
}

// Keep-right trigger: would velocity `pref` come within `r` of a neighbour at `rel`
// (|rel|^2 = dist_sq) that keeps its velocity `v_k`? No time limit: agents that ORCA has
// slowed to a stop in a symmetric standoff must still see the conflict.
bool closing_within(const Eigen::Vector2d& rel, double dist_sq, const Eigen::Vector2d& pref,
                    const Eigen::Vector2d& v_k, double r) {
  const Eigen::Vector2d w = pref - v_k;
  const double along = rel.dot(w);
  const double w_sq = w.squaredNorm();
  return along > 0.0 && dist_sq * w_sq - along * along < r * r * w_sq;  // closing, miss < r
}

}  // namespace

void CrowdPlanner::compute_one(std::size_t i, Scratch& s, Search search) {
  const AgentParams& a = params_[i];
  Eigen::Vector2d pref = preferred(i);
  if (!a.cooperative) {
    new_vel_[i] = heading_vel_[i] = clamp_speed(pref, a.max_speed_mps);
    arrived_[i] = !has_goal_[i] || at_goal_[i];
    return;
  }
  int count = 0;
  if (a.max_neighbors > 0) {
    const int self = static_cast<int>(i);
    KdTree::Neighbor* out = s.neighbors.data();
    switch (search) {
      case Search::kLists:
        count = lists_->nearest(self, pos_, a.neighbor_dist_m, a.max_neighbors, out, s.sorted);
        break;
      case Search::kGathered:
        count = tree_.nearest_among(s.candidates, pos_[i], self, a.neighbor_dist_m, a.max_neighbors,
                                    out);
        break;
      case Search::kTree:
        count = tree_.nearest(pos_[i], self, a.neighbor_dist_m, a.max_neighbors, out);
        break;
    }
  }
  bool arrived = !has_goal_[i] || settled_[i];  // settled: at the goal, with hysteresis
  const bool is_blocked = !arrived && blocked(i, s, count);
  if (is_blocked) {
    arrived = true;
    pref.setZero();
  }
  blocked_[i] = is_blocked ? 1 : 0;
  arrived_[i] = arrived;
  s.obstacle_near.clear();
  if (!obstacles_.empty()) {
    // RVO2's obstacle range: what the agent could reach within tau_obst, plus its radius.
    const double range = a.time_horizon_obst_s * a.max_speed_mps + body_[i].radius;
    obstacles_.neighbors(pos_[i], range * range, s.obstacle_near);
  }
  if (count == 0 && s.obstacle_near.empty()) {
    new_vel_[i] = heading_vel_[i] = clamp_speed(pref, a.max_speed_mps);
    return;
  }
  if (a.planner == Planner::kRvo) {
    if (params_crowd_.symmetry_bias_rad > 0.0 && pref.squaredNorm() > kTiny && count > 0 &&
        on_collision_course(i, pref, s, count)) {
      pref = Eigen::Vector2d(bias_cos_ * pref.x() + bias_sin_ * pref.y(),
                             -bias_sin_ * pref.x() + bias_cos_ * pref.y());  // keep right
    }
    const Eigen::Vector2d v =
        count > 0 ? rvo(i, pref, s, count) : clamp_speed(pref, a.max_speed_mps);
    new_vel_[i] = heading_vel_[i] = s.obstacle_near.empty() ? v : keep_off_obstacles(i, v, s);
  } else if (a.model == KinematicModel::kDifferentialDrive) {
    heading_vel_[i] = orca(i, pref, s, count, &new_vel_[i]);
  } else {
    new_vel_[i] = heading_vel_[i] = orca(i, pref, s, count, nullptr);
  }
}

bool CrowdPlanner::holds_goal_against(std::size_t i, std::size_t k) const {
  if (!anchored(i) || anchored(k) || !has_goal_[k]) return false;
  const double r = body_[i].radius + body_[k].radius;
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
  // Would the preferred velocity hit a neighbour (within the neighbour distance)?
  for (int n = 0; n < count; ++n) {
    const auto k = static_cast<std::size_t>(s.neighbors[static_cast<std::size_t>(n)].index);
    const Eigen::Vector2d p = pos_[k] - pos_[i];
    const double r =
        (body_[i].radius + body_[k].radius) * (1.0 + params_crowd_.orca_buffer_ratio) + 1e-6;
    if (closing_within(p, p.squaredNorm(), pref, vel_[k], r)) return true;
  }
  return false;
}

Eigen::Vector2d CrowdPlanner::orca(std::size_t i, const Eigen::Vector2d& pref_in, Scratch& s,
                                   int count, Eigen::Vector2d* in_strip) const {
  const AgentParams& a = params_[i];
  // Copies and raw pointers: Eigen stores the half-planes through may-alias vector types, so
  // anything read through a member or reference would be reloaded after every store.
  const Body me = body_[i];
  const Body* const bodies = body_.data();
  const KdTree::Neighbor* const neighbors = s.neighbors.data();
  // Locals, so that writing half-planes does not force the compiler to reload them.
  const CrowdParams& cp = params_crowd_;
  const double dt = cp.dt_s;
  const double inv_tau = 1.0 / a.time_horizon_s;
  const double inv_dt = 1.0 / dt;
  const double buffer = 1.0 + cp.orca_buffer_ratio;
  const double barrier_reach = 4.0 * dt * a.max_speed_mps;
  // Responsibility by (cooperative, i > k), the lower id's first: read from a table, not
  // branched on (data-dependent); and the barrier's share, 1 - responsibility.
  const double skew = cp.priority_skew;
  const double responsibility_of[2][2] = {{1.0, 1.0}, {0.5 + -skew, 0.5 + skew}};
  const double barrier_share_of[2][2] = {
      {1.0 - responsibility_of[0][0], 1.0 - responsibility_of[0][1]},
      {1.0 - responsibility_of[1][0], 1.0 - responsibility_of[1][1]}};
  const double max_speed = a.max_speed_mps;
  const bool use_barrier = cp.step_barrier;
  const bool bias = cp.symmetry_bias_rad > 0.0 && pref_in.squaredNorm() > kTiny;
  const Eigen::Vector2d v_i(me.vx, me.vy);
  // Hard half-planes go to `lines` after kStrip free slots (for the heading strip), soft ones
  // to `soft`, then after the hard.
  constexpr std::size_t kStrip = 2;
  HalfPlane* strip_lines = s.lines.data();
  HalfPlane* lines = strip_lines + kStrip;
  HalfPlane* soft_lines = s.soft.data();
  // Obstacle half-planes first, hard (as RVO2: the 3-D fallback never relaxes them).
  const std::size_t room = kStrip + s.obstacle_near.size() + 2 * static_cast<std::size_t>(count);
  if (s.lines.size() < room) {
    s.lines.resize(room);
    strip_lines = s.lines.data();
    lines = strip_lines + kStrip;
  }
  std::size_t hard = 0, soft = 0;
  if (!s.obstacle_near.empty()) {
    hard = obstacle_half_planes(obstacles_, s.obstacle_near, Eigen::Vector2d(me.x, me.y), v_i,
                                me.radius, 1.0 / a.time_horizon_obst_s, lines);
  }
  bool conflict = false;
  for (int n = 0; n < count; ++n) {
    const KdTree::Neighbor nbr = neighbors[n];
    const auto k = static_cast<std::size_t>(nbr.index);
    const Body other = bodies[k];
    const Eigen::Vector2d rel(other.x - me.x, other.y - me.y);
    const Eigen::Vector2d v_k(other.vx, other.vy);
    const double r = me.radius + other.radius;
    if (bias && !conflict) {
      conflict = closing_within(rel, nbr.dist_sq, pref_in, v_k, r * buffer + 1e-6);
    }
    // An agent anchored on a goal that the other one also wants holds it: the other takes
    // all of the avoidance (and then stops next to it), the anchored one keeps only its
    // barrier, so it is not pushed off its goal.
    bool cooperative = (other.flags & kCooperative) != 0, i_holds = false;
    if ((me.flags | other.flags) & kAnchored) {
      cooperative = cooperative && !holds_goal_against(k, i);
      i_holds = (other.flags & kCooperative) && holds_goal_against(i, k);
    }
    // Right of way by id breaks symmetric standoffs: the lower id takes less of the
    // avoidance (the responsibilities of a pair still add up to 1).
    const auto coop = static_cast<std::size_t>(cooperative),
               order = static_cast<std::size_t>(i > k);
    const double responsibility = responsibility_of[coop][order];
    const double reach = r + barrier_reach;
    if (use_barrier && nbr.dist_sq < reach * reach &&
        step_barrier(rel, r, v_k, cooperative, barrier_share_of[coop][order], dt, max_speed,
                     lines[hard])) {
      ++hard;
    }
    if (i_holds) continue;
    soft_lines[soft++] =
        orca_half_plane({rel, v_i - v_k, r * buffer, responsibility}, v_i, inv_tau, inv_dt);
  }
  Eigen::Vector2d pref = pref_in;
  if (conflict) {
    pref = Eigen::Vector2d(bias_cos_ * pref.x() + bias_sin_ * pref.y(),
                           -bias_sin_ * pref.x() + bias_cos_ * pref.y());  // keep right
  }
  std::copy(soft_lines, soft_lines + soft, lines + hard);
  const Eigen::Vector2d v = solve_velocity(std::span<const HalfPlane>(lines, hard + soft), hard,
                                           max_speed, pref, cp.fallback_slack_mps, s.lp3);
  if (in_strip != nullptr) {
    // Differential drive: the robot moves (v . h) h, so |v . n| dt <= E keeps it within E of
    // the holonomic path; the strip |v . n| <= E / dt is kept as two more hard half-planes,
    // in front of the same neighbours' ones.
    const Eigen::Vector2d h(std::cos(yaw_[i]), std::sin(yaw_[i]));
    const Eigen::Vector2d n(-h.y(), h.x());
    const double c = cp.ddr_tracking_error_m / dt;
    strip_lines[0] = {c * n, -h};
    strip_lines[1] = {-c * n, h};
    *in_strip = solve_velocity(std::span<const HalfPlane>(strip_lines, kStrip + hard + soft),
                               kStrip + hard, max_speed, pref, cp.fallback_slack_mps, s.lp3);
  }
  return v;
}

Eigen::Vector2d CrowdPlanner::rvo(std::size_t i, const Eigen::Vector2d& pref, Scratch& s,
                                  int count) const {
  s.rvo.clear();
  for (int n = 0; n < count; ++n) {
    const auto k = static_cast<std::size_t>(s.neighbors[static_cast<std::size_t>(n)].index);
    RvoNeighbor nb;
    nb.relative_position_m = pos_[k] - pos_[i];
    if (holds_goal_against(i, k) && cooperative(k)) continue;  // k avoids i (see orca())
    const bool reciprocal = cooperative(k) && !holds_goal_against(k, i);
    nb.apex_mps = reciprocal ? Eigen::Vector2d(0.5 * (vel_[i] + vel_[k])) : vel_[k];
    nb.combined_radius_m = body_[i].radius + body_[k].radius;  // VO^8 = 2 R_i
    s.rvo.push_back(nb);
  }
  return rvo_velocity(pref, params_[i].max_speed_mps, s.rvo, params_crowd_.rvo).velocity_mps;
}

Eigen::Vector2d CrowdPlanner::keep_off_obstacles(std::size_t i, const Eigen::Vector2d& v,
                                                 Scratch& s) const {
  s.obstacle_lines.resize(s.obstacle_near.size());
  const std::size_t n =
      obstacle_half_planes(obstacles_, s.obstacle_near, pos_[i], vel_[i], body_[i].radius,
                           1.0 / params_[i].time_horizon_obst_s, s.obstacle_lines.data());
  Eigen::Vector2d result;
  solve_lp2(std::span<const HalfPlane>(s.obstacle_lines.data(), n), params_[i].max_speed_mps, v,
            false, result);
  return result;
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
  // ORCA adaptation: turn towards the holonomic ORCA velocity as eq. 4.24 does, drive the
  // projection of the strip's velocity on the heading.
  ControlInput in;
  const Eigen::Vector2d& target = heading_vel_[i];
  if (target.squaredNorm() > kTiny) {
    in.yaw_rate_radps = diff_drive_control(state, target, limits).yaw_rate_radps;
  }
  const Eigen::Vector2d h(std::cos(yaw_[i]), std::sin(yaw_[i]));
  in.forward_mps = std::clamp(new_vel_[i].dot(h), -a.max_speed_mps, a.max_speed_mps);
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
