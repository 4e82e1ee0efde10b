#pragma once
// Reciprocal velocity obstacles as the thesis uses them (Appendix A3.2, eq. A.4-A.20):
// sample candidate velocities on rings of speed M and headings 0, n, 2n, ... < 2 pi, discard
// those inside any RVO cone, take the suitable one closest to the ideal velocity (A.15),
// else the one with the smallest velocity selection factor VSF (A.16-A.20).
#include <Eigen/Core>
#include <span>

namespace tcf::motion {

/// Parameters of the sampled RVO planner.
struct RvoParams {
  double angle_step_rad = 0.1;  ///< n of eq. A.9 (thesis: 0.1), in (0, pi]
  int speed_steps = 5;          ///< rings M = V_min + k (V_max - V_min) / steps, k = 0..steps, >= 1
  double min_speed_mps = 0.0;   ///< V_min (a zero ring is a single candidate v = 0), >= 0
  double collision_weight_m = 0.5;  ///< w of eq. A.17 (no thesis value), > 0
  bool include_ideal = true;        ///< also test v_id itself, so a free robot drives straight
};

/// One neighbour k as seen by robot i.
struct RvoNeighbor {
  Eigen::Vector2d relative_position_m;  ///< p_k - p_i
  Eigen::Vector2d apex_mps;             ///< 0.5 (v_i + v_k) (eq. A.5); v_k if k does not yield
  double combined_radius_m = 0.0;       ///< 2 R_i in the thesis (VO^8); R_i + R_k in general
};

/// Result of one RVO evaluation.
struct RvoResult {
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();  ///< v_opt
  bool suitable = true;  ///< false: no candidate was collision-free; chosen by VSF (A.16)
};

/// True if candidate v lies in the RVO cone of `k` (phi_Delta between the boundaries of
/// eq. A.10-A.12). A candidate equal to the apex counts as inside only while overlapping.
bool in_rvo(const Eigen::Vector2d& v, const RvoNeighbor& k);

/// Time to collision t_c of eq. A.18-A.20 for a candidate inside the cone (> 0; 1e-6 s when
/// the two already overlap).
double time_to_collision(const Eigen::Vector2d& v, const RvoNeighbor& k);

/// v_opt of eq. A.15 / A.16 for ideal velocity v_id (eq. A.4) and speed limit V_max.
RvoResult rvo_velocity(const Eigen::Vector2d& ideal_mps, double max_speed_mps,
                       std::span<const RvoNeighbor> neighbors, const RvoParams& params);

}  // namespace tcf::motion
