#include "robot_agent/motion/rvo.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace tcf::motion {

namespace {
constexpr double kMinTimeToCollision_s = 1e-6;
constexpr double kZero = 1e-12;

// Unit vectors of the headings 0, n, 2n, ... < 2 pi (eq. A.9), cached per thread.
const std::vector<Eigen::Vector2d>& heading_table(double step_rad) {
  thread_local double cached_step = -1.0;
  thread_local std::vector<Eigen::Vector2d> table;
  if (step_rad != cached_step) {
    table.clear();
    for (int h = 0; h * step_rad < 2.0 * std::numbers::pi - 1e-12; ++h) {
      table.emplace_back(std::cos(h * step_rad), std::sin(h * step_rad));
    }
    cached_step = step_rad;
  }
  return table;
}
}  // namespace

bool in_rvo(const Eigen::Vector2d& v, const RvoNeighbor& k) {
  const Eigen::Vector2d d = v - k.apex_mps;  // direction whose heading is phi_Delta (A.12)
  const Eigen::Vector2d& p = k.relative_position_m;
  const double dist_sq = p.squaredNorm();
  const double r_sq = k.combined_radius_m * k.combined_radius_m;
  const double d_sq = d.squaredNorm();
  if (d_sq <= kZero) return dist_sq <= r_sq;
  const double along = d.dot(p);
  if (along <= 0.0) return false;    // heading away from k: outside the cone
  if (dist_sq <= r_sq) return true;  // overlapping: theta_R = pi/2 (eq. A.7 saturates)
  // |phi_Delta - theta_ik| <= theta_R  <=>  cos^2 >= cos^2(theta_R) = 1 - (2R / d)^2 (A.7).
  return along * along >= d_sq * (dist_sq - r_sq);
}

double time_to_collision(const Eigen::Vector2d& v, const RvoNeighbor& k) {
  const Eigen::Vector2d d = v - k.apex_mps;
  const double speed = d.norm();  // denominator of eq. A.18
  const Eigen::Vector2d& p = k.relative_position_m;
  const double dist = p.norm();          // VO^7
  const double r = k.combined_radius_m;  // VO^8
  if (speed <= kZero || dist <= r) return kMinTimeToCollision_s;
  const double cos_phi1 = d.dot(p) / (speed * dist);  // phi_1 of eq. A.19
  const double sin_phi1 = std::abs(d.x() * p.y() - d.y() * p.x()) / (speed * dist);
  const double s = std::min(1.0, dist * sin_phi1 / r);  // sin(phi_2), eq. A.20
  const double numerator = std::abs(dist * cos_phi1) - std::abs(r * std::sqrt(1.0 - s * s));
  return std::max(numerator / speed, kMinTimeToCollision_s);  // eq. A.18, t_c > 0
}

RvoResult rvo_velocity(const Eigen::Vector2d& ideal_mps, double max_speed_mps,
                       std::span<const RvoNeighbor> neighbors, const RvoParams& params) {
  double best_dist = std::numeric_limits<double>::infinity();
  Eigen::Vector2d best = Eigen::Vector2d::Zero();
  double best_vsf = std::numeric_limits<double>::infinity();
  Eigen::Vector2d best_unsuitable = Eigen::Vector2d::Zero();

  // dist = |v - v_id| of A.15, A.17.
  auto consider = [&](const Eigen::Vector2d& v, double dist) {
    // Test all cones; t_c only matters while no suitable candidate exists.
    double min_tc = std::numeric_limits<double>::infinity();
    bool suitable = true;
    for (const RvoNeighbor& k : neighbors) {
      if (!in_rvo(v, k)) continue;
      suitable = false;
      if (best_dist < std::numeric_limits<double>::infinity()) break;
      min_tc = std::min(min_tc, time_to_collision(v, k));
    }
    if (suitable) {
      if (dist < best_dist) {  // eq. A.15
        best_dist = dist;
        best = v;
      }
    } else if (best_dist == std::numeric_limits<double>::infinity()) {
      const double vsf = params.collision_weight_m / min_tc + dist;  // eq. A.17
      if (vsf < best_vsf) {                                          // eq. A.16
        best_vsf = vsf;
        best_unsuitable = v;
      }
    }
  };

  if (params.include_ideal) {
    const double s = ideal_mps.norm();
    const Eigen::Vector2d v =
        s > max_speed_mps ? Eigen::Vector2d(ideal_mps * (max_speed_mps / s)) : ideal_mps;
    consider(v, (v - ideal_mps).norm());
  }
  const int rings = std::max(1, params.speed_steps);
  const std::vector<Eigen::Vector2d>& headings = heading_table(params.angle_step_rad);
  for (int m = 0; m <= rings; ++m) {
    const double speed =
        params.min_speed_mps + (max_speed_mps - params.min_speed_mps) * m / rings;  // eq. A.9
    if (speed <= kZero) {
      consider(Eigen::Vector2d::Zero(), ideal_mps.norm());
      continue;
    }
    for (const Eigen::Vector2d& unit : headings) {
      const Eigen::Vector2d v = speed * unit;  // v_{M, phi} of eq. A.9
      const double dist = (v - ideal_mps).norm();
      if (dist >= best_dist) continue;  // cannot beat the best suitable
      consider(v, dist);
    }
  }
  RvoResult result;
  result.suitable = best_dist < std::numeric_limits<double>::infinity();
  result.velocity_mps = result.suitable ? best : best_unsuitable;
  return result;
}

}  // namespace tcf::motion
