#pragma once
// The 2-D linear programs of ORCA (van den Berg et al. 2011, Section 5.2): find the velocity
// closest to a preferred one inside a disc of maximum speed and a set of half-planes; if the
// half-planes have no common point, the 3-D fallback finds the velocity that minimises the
// largest violation of the soft constraints while keeping the hard ones.
#include <Eigen/Core>
#include <span>
#include <vector>

namespace tcf::motion {

/// A half-plane of permitted velocities: the closed side to the left of the directed line
/// through `point` along unit vector `direction`, i.e. det(direction, point - v) <= 0.
struct HalfPlane {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();       ///< m/s
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  ///< unit length
};

/// 2-D determinant (z of the cross product).
inline double det2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Incremental 2-D LP: the velocity in the disc |v| <= radius and all half-planes that is
/// closest to `preferred` (or, if `direction_opt`, extreme along the unit vector
/// `preferred`). Returns lines.size() on success, else the index of the first half-plane
/// that could not be met (`result` then holds the best velocity before it).
std::size_t solve_lp2(std::span<const HalfPlane> lines, double radius,
                      const Eigen::Vector2d& preferred, bool direction_opt,
                      Eigen::Vector2d& result);

/// 3-D fallback from line `begin` on: keeps the first `hard_count` half-planes strictly and
/// minimises the largest signed distance by which `result` violates the others.
/// `scratch` is reused storage.
void solve_lp3(std::span<const HalfPlane> lines, std::size_t hard_count, std::size_t begin,
               double radius, Eigen::Vector2d& result, std::vector<HalfPlane>& scratch);

/// Both: the ORCA velocity for half-planes `lines` (the first hard_count are hard). When the
/// 3-D fallback was needed and fallback_slack > 0, the soft half-planes are relaxed by the
/// least achievable violation + fallback_slack (m/s) and the velocity closest to `preferred`
/// within them is taken, so crowded agents keep a bias towards their goal.
Eigen::Vector2d solve_velocity(std::span<const HalfPlane> lines, std::size_t hard_count,
                               double radius, const Eigen::Vector2d& preferred,
                               double fallback_slack, std::vector<HalfPlane>& scratch);

}  // namespace tcf::motion
