#include "robot_agent/motion/linear_program.hpp"

#include <algorithm>
#include <cmath>

namespace tcf::motion {

namespace {

constexpr double kParallel = 1e-9;  // |det| below this: lines treated as parallel

// 1-D LP on line `no`, subject to the disc and half-planes [0, no) (eq. of Section 5.2).
// The objective is a template parameter: the 3-D fallback's calls (direction) interleave
// with the others (closest point), so a run-time flag is a mispredicted branch.
template <bool kDirectionOpt>
bool solve_lp1(std::span<const HalfPlane> lines, std::size_t no, double radius,
               const Eigen::Vector2d& preferred, Eigen::Vector2d& result) {
  const HalfPlane& line = lines[no];
  const double dot = line.point.dot(line.direction);
  const double disc = dot * dot + radius * radius - line.point.squaredNorm();
  if (disc < 0.0) return false;  // the disc lies entirely outside this half-plane
  const double sqrt_disc = std::sqrt(disc);
  double t_left = -dot - sqrt_disc;
  double t_right = -dot + sqrt_disc;
  for (std::size_t i = 0; i < no; ++i) {
    const double denominator = det2(line.direction, lines[i].direction);
    const double numerator = det2(lines[i].direction, line.point - lines[i].point);
    if (std::abs(denominator) <= kParallel) {
      if (numerator < 0.0) return false;  // parallel and on the forbidden side
      continue;
    }
    const double t = numerator / denominator;
    if (denominator >= 0.0) {
      t_right = std::min(t_right, t);
    } else {
      t_left = std::max(t_left, t);
    }
    if (t_left > t_right) return false;
  }
  if constexpr (kDirectionOpt) {
    result = line.point + (preferred.dot(line.direction) > 0.0 ? t_right : t_left) * line.direction;
  } else {
    const double t = std::clamp(line.direction.dot(preferred - line.point), t_left, t_right);
    result = line.point + t * line.direction;
  }
  return true;
}

template <bool kDirectionOpt>
std::size_t solve_lp2_as(std::span<const HalfPlane> lines, double radius,
                         const Eigen::Vector2d& preferred, Eigen::Vector2d& result) {
  if constexpr (kDirectionOpt) {
    result = preferred * radius;
  } else if (preferred.squaredNorm() > radius * radius) {
    result = preferred.normalized() * radius;
  } else {
    result = preferred;
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (det2(lines[i].direction, lines[i].point - result) > 0.0) {
      const Eigen::Vector2d previous = result;
      if (!solve_lp1<kDirectionOpt>(lines, i, radius, preferred, result)) {
        result = previous;
        return i;
      }
    }
  }
  return lines.size();
}

}  // namespace

std::size_t solve_lp2(std::span<const HalfPlane> lines, double radius,
                      const Eigen::Vector2d& preferred, bool direction_opt,
                      Eigen::Vector2d& result) {
  return direction_opt ? solve_lp2_as<true>(lines, radius, preferred, result)
                       : solve_lp2_as<false>(lines, radius, preferred, result);
}

void solve_lp3(std::span<const HalfPlane> lines, std::size_t hard_count, std::size_t begin,
               double radius, Eigen::Vector2d& result, std::vector<HalfPlane>& scratch) {
  double distance = 0.0;
  // The hard lines head every sub-problem and solve_lp2 leaves them unchanged: copied once.
  scratch.assign(lines.begin(), lines.begin() + static_cast<std::ptrdiff_t>(hard_count));
  for (std::size_t i = begin; i < lines.size(); ++i) {
    if (det2(lines[i].direction, lines[i].point - result) <= distance) continue;
    // Violated by more than the current worst: optimise along line i, projecting the other
    // soft lines onto it (their bisectors with line i).
    scratch.resize(hard_count);
    for (std::size_t j = hard_count; j < i; ++j) {
      HalfPlane projected;
      const double determinant = det2(lines[i].direction, lines[j].direction);
      if (std::abs(determinant) <= kParallel) {
        if (lines[i].direction.dot(lines[j].direction) > 0.0) continue;  // same direction
        projected.point = 0.5 * (lines[i].point + lines[j].point);
      } else {
        projected.point =
            lines[i].point +
            (det2(lines[j].direction, lines[i].point - lines[j].point) / determinant) *
                lines[i].direction;
      }
      projected.direction = (lines[j].direction - lines[i].direction).normalized();
      scratch.push_back(projected);
    }
    const Eigen::Vector2d previous = result;
    const Eigen::Vector2d outward(-lines[i].direction.y(), lines[i].direction.x());
    if (solve_lp2_as<true>(scratch, radius, outward, result) < scratch.size()) {
      result = previous;  // only numerical error can get here; keep the last result
    }
    distance = det2(lines[i].direction, lines[i].point - result);
  }
}

Eigen::Vector2d solve_velocity(std::span<const HalfPlane> lines, std::size_t hard_count,
                               double radius, const Eigen::Vector2d& preferred,
                               double fallback_slack, std::vector<HalfPlane>& scratch) {
  Eigen::Vector2d result;
  const std::size_t failed = solve_lp2_as<false>(lines, radius, preferred, result);
  if (failed == lines.size()) return result;
  solve_lp3(lines, hard_count, failed, radius, result, scratch);
  if (fallback_slack <= 0.0) return result;
  // Among velocities that violate no soft half-plane by more than the least achievable
  // violation + slack, take the one closest to the preferred velocity.
  double worst = 0.0;
  for (std::size_t i = hard_count; i < lines.size(); ++i) {
    worst = std::max(worst, det2(lines[i].direction, lines[i].point - result));
  }
  const double shift = worst + fallback_slack;
  scratch.assign(lines.begin(), lines.end());
  for (std::size_t i = hard_count; i < scratch.size(); ++i) {
    const Eigen::Vector2d& d = scratch[i].direction;
    scratch[i].point -= shift * Eigen::Vector2d(-d.y(), d.x());
  }
  Eigen::Vector2d relaxed;
  if (solve_lp2_as<false>(scratch, radius, preferred, relaxed) == scratch.size()) {
    result = relaxed;
  }
  return result;
}

}  // namespace tcf::motion
