#pragma once
// ORCA half-planes (optimal reciprocal collision avoidance, van den Berg, Guy, Lin, Manocha
// 2011): for each neighbour, the half-plane of velocities that avoids it for the time horizon
// tau, given that the neighbour takes `responsibility` 1 - r of the avoidance.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "robot_agent/motion/linear_program.hpp"

namespace tcf::motion {

/// One neighbour as seen by the agent computing its velocity.
struct OrcaNeighbor {
  Eigen::Vector2d relative_position_m;    ///< p_j - p_i
  Eigen::Vector2d relative_velocity_mps;  ///< v_i - v_j
  double combined_radius_m = 0.0;         ///< r_i + r_j, > 0
  double responsibility = 0.5;            ///< share of the avoidance taken by i, (0, 1]
};

/// The ORCA half-plane of `own_velocity_mps` against one neighbour. inv_horizon = 1 / tau;
/// inv_dt = 1 / time step, used when the two already overlap (resolve within one step).
/// Inline: it runs once per neighbour per agent per step.
inline HalfPlane orca_half_plane(const OrcaNeighbor& neighbor,
                                 const Eigen::Vector2d& own_velocity_mps, double inv_horizon,
                                 double inv_dt) {
  const double px = neighbor.relative_position_m.x(), py = neighbor.relative_position_m.y();
  const double vx = neighbor.relative_velocity_mps.x(), vy = neighbor.relative_velocity_mps.y();
  const double r = neighbor.combined_radius_m;
  const double dist_sq = px * px + py * py;
  const double r_sq = r * r;
  double dx, dy;  // line direction
  double ux, uy;  // smallest change of relative velocity that leaves the velocity obstacle
  if (dist_sq > r_sq) {
    // Velocity obstacle: truncated cone with apex 0, cut off by the disc (p / tau, r / tau).
    const double wx = vx - inv_horizon * px, wy = vy - inv_horizon * py;  // cut-off centre -> v
    const double w_sq = wx * wx + wy * wy;
    const double dot = wx * px + wy * py;
    if (dot < 0.0 && dot * dot > r_sq * w_sq) {
      // Closest boundary point is on the cut-off circle.
      const double w_len = std::sqrt(w_sq);
      const double nx = wx / w_len, ny = wy / w_len;
      dx = ny;
      dy = -nx;
      const double m = r * inv_horizon - w_len;
      ux = m * nx;
      uy = m * ny;
    } else {
      // Closest boundary point is on a leg of the cone.
      const double leg = std::sqrt(dist_sq - r_sq);
      const double inv = 1.0 / dist_sq;
      if (px * wy - py * wx > 0.0) {  // left leg
        dx = (px * leg - py * r) * inv;
        dy = (px * r + py * leg) * inv;
      } else {  // right leg
        dx = -(px * leg + py * r) * inv;
        dy = -(-px * r + py * leg) * inv;
      }
      const double along = vx * dx + vy * dy;
      ux = along * dx - vx;
      uy = along * dy - vy;
    }
  } else {
    // Already overlapping: leave the overlap within one time step.
    const double wx = vx - inv_dt * px, wy = vy - inv_dt * py;
    const double w_len = std::sqrt(wx * wx + wy * wy);
    const double nx = w_len > 0.0 ? wx / w_len : -1.0, ny = w_len > 0.0 ? wy / w_len : 0.0;
    dx = ny;
    dy = -nx;
    const double m = r * inv_dt - w_len;
    ux = m * nx;
    uy = m * ny;
  }
  const double share = neighbor.responsibility;
  return {Eigen::Vector2d(own_velocity_mps.x() + share * ux, own_velocity_mps.y() + share * uy),
          Eigen::Vector2d(dx, dy)};
}

/// One-step separation barrier (TCF's addition to ORCA, kept as a hard constraint): with
/// p^ = unit(p_j - p_i) and gap g = max(0, |p_j - p_i| - (r_i + r_j) - margin), agent i keeps
///   v . p^ <= share g / dt                (cooperative j keeps the other 1 - share), or
///   v . p^ <= v_j . p^ + g / dt           (j does not yield).
/// If both agents of a pair meet it, their distance along p^ shrinks by at most g over the
/// step, so they cannot overlap by the end of it. v = 0 meets every cooperative barrier, so
/// the hard set is never empty. Returns false if the barrier cannot bind (bound >= max_speed).
/// Inline: it runs for every neighbour within reach of every agent every step.
inline bool step_barrier(const Eigen::Vector2d& relative_position_m, double combined_radius_m,
                         const Eigen::Vector2d& neighbor_velocity_mps, bool cooperative,
                         double share, double dt_s, double max_speed_mps, HalfPlane& out) {
  constexpr double kMargin_m = 1e-6;  // absorbs rounding so touching never reads as overlap
  const double dist = relative_position_m.norm();
  if (dist <= 0.0) return false;
  const Eigen::Vector2d unit = relative_position_m / dist;
  const double gap = std::max(0.0, dist - combined_radius_m - kMargin_m);
  const double bound =
      cooperative ? share * gap / dt_s : neighbor_velocity_mps.dot(unit) + gap / dt_s;
  if (bound >= max_speed_mps) return false;
  out.point = bound * unit;
  out.direction = Eigen::Vector2d(-unit.y(), unit.x());  // permitted: v . unit <= bound
  return true;
}

}  // namespace tcf::motion
