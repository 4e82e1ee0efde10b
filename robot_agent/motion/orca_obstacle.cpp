#include "robot_agent/motion/orca_obstacle.hpp"

#include <cmath>
#include <limits>

#include "robot_agent/motion/obstacle_set.hpp"

namespace tcf::motion {

namespace {

Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

// Unit directions of the two tangents from the origin to the disc of radius r at p
// (|p| > r): the left one (counter-clockwise of p) and the right one.
Eigen::Vector2d left_tangent(const Eigen::Vector2d& p, double r) {
  const double d_sq = p.squaredNorm();
  const double leg = std::sqrt(d_sq - r * r);
  return Eigen::Vector2d(p.x() * leg - p.y() * r, p.x() * r + p.y() * leg) / d_sq;
}
Eigen::Vector2d right_tangent(const Eigen::Vector2d& p, double r) {
  const double d_sq = p.squaredNorm();
  const double leg = std::sqrt(d_sq - r * r);
  return Eigen::Vector2d(p.x() * leg + p.y() * r, -p.x() * r + p.y() * leg) / d_sq;
}

}  // namespace

std::size_t obstacle_half_planes(const ObstacleSet& obstacles,
                                 std::span<const ObstacleSet::Neighbor> near,
                                 const Eigen::Vector2d& position_m,
                                 const Eigen::Vector2d& velocity_mps, double radius_m,
                                 double inv_horizon, HalfPlane* out) {
  const double r = radius_m;
  const double r_sq = r * r;
  const Eigen::Vector2d& v = velocity_mps;
  std::size_t count = 0;
  for (const ObstacleSet::Neighbor& nb : near) {
    const ObstacleVertex* o1 = &obstacles.vertex(nb.vertex);
    const ObstacleVertex* o2 = &obstacles.vertex(o1->next);
    const Eigen::Vector2d rel1 = o1->point - position_m;
    const Eigen::Vector2d rel2 = o2->point - position_m;
    // Skip an edge whose cut-off disc centres both lie beyond a half-plane already made.
    bool covered = false;
    for (std::size_t j = 0; j < count && !covered; ++j) {
      covered = det2(inv_horizon * rel1 - out[j].point, out[j].direction) - inv_horizon * r >=
                    -kRvoEpsilon &&
                det2(inv_horizon * rel2 - out[j].point, out[j].direction) - inv_horizon * r >=
                    -kRvoEpsilon;
    }
    if (covered) continue;
    const double dist_sq1 = rel1.squaredNorm();
    const double dist_sq2 = rel2.squaredNorm();
    const Eigen::Vector2d edge = o2->point - o1->point;
    const double s = (-rel1).dot(edge) / edge.squaredNorm();
    const double dist_sq_line = (-rel1 - s * edge).squaredNorm();
    HalfPlane& line = out[count];
    // Already touching: move away from the vertex or edge (non-convex vertices are covered
    // by their neighbouring edges).
    if (s < 0.0 && dist_sq1 <= r_sq) {
      if (o1->convex) {
        line = {Eigen::Vector2d::Zero(), perp(rel1).normalized()};
        ++count;
      }
      continue;
    }
    if (s > 1.0 && dist_sq2 <= r_sq) {
      if (o2->convex && det2(rel2, o2->direction) >= 0.0) {
        line = {Eigen::Vector2d::Zero(), perp(rel2).normalized()};
        ++count;
      }
      continue;
    }
    if (s >= 0.0 && s <= 1.0 && dist_sq_line <= r_sq) {
      line = {Eigen::Vector2d::Zero(), -o1->direction};
      ++count;
      continue;
    }
    // Legs of the cone. Seen obliquely, both come from one vertex; at a non-convex vertex the
    // leg continues the edge.
    Eigen::Vector2d left_leg, right_leg;
    if (s < 0.0 && dist_sq_line <= r_sq) {
      if (!o1->convex) continue;
      o2 = o1;
      left_leg = left_tangent(rel1, r);
      right_leg = right_tangent(rel1, r);
    } else if (s > 1.0 && dist_sq_line <= r_sq) {
      if (!o2->convex) continue;
      o1 = o2;
      left_leg = left_tangent(rel2, r);
      right_leg = right_tangent(rel2, r);
    } else {
      left_leg = o1->convex ? left_tangent(rel1, r) : Eigen::Vector2d(-o1->direction);
      right_leg = o2->convex ? right_tangent(rel2, r) : o1->direction;
    }
    // A leg pointing into the neighbouring edge is replaced by that edge ("foreign": the
    // neighbouring edge's own half-plane handles velocities projected onto it).
    const ObstacleVertex& left_neighbor = obstacles.vertex(o1->previous);
    bool left_foreign = false, right_foreign = false;
    if (o1->convex && det2(left_leg, -left_neighbor.direction) >= 0.0) {
      left_leg = -left_neighbor.direction;
      left_foreign = true;
    }
    if (o2->convex && det2(right_leg, o2->direction) <= 0.0) {
      right_leg = o2->direction;
      right_foreign = true;
    }
    const Eigen::Vector2d left_cutoff = inv_horizon * (o1->point - position_m);
    const Eigen::Vector2d right_cutoff = inv_horizon * (o2->point - position_m);
    const Eigen::Vector2d cutoff = right_cutoff - left_cutoff;
    const bool same = o1 == o2;
    const double t = same ? 0.5 : (v - left_cutoff).dot(cutoff) / cutoff.squaredNorm();
    const double t_left = (v - left_cutoff).dot(left_leg);
    const double t_right = (v - right_cutoff).dot(right_leg);
    // Nearest boundary point of the velocity obstacle to v: a cut-off circle, ...
    if ((t < 0.0 && t_left < 0.0) || (same && t_left < 0.0 && t_right < 0.0)) {
      const Eigen::Vector2d w = (v - left_cutoff).normalized();
      line = {left_cutoff + r * inv_horizon * w, Eigen::Vector2d(w.y(), -w.x())};
      ++count;
      continue;
    }
    if (t > 1.0 && t_right < 0.0) {
      const Eigen::Vector2d w = (v - right_cutoff).normalized();
      line = {right_cutoff + r * inv_horizon * w, Eigen::Vector2d(w.y(), -w.x())};
      ++count;
      continue;
    }
    // ... or the cut-off segment, the left leg or the right leg, whichever is nearest.
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const double d_cutoff =
        (t < 0.0 || t > 1.0 || same) ? kInf : (v - (left_cutoff + t * cutoff)).squaredNorm();
    const double d_left =
        t_left < 0.0 ? kInf : (v - (left_cutoff + t_left * left_leg)).squaredNorm();
    const double d_right =
        t_right < 0.0 ? kInf : (v - (right_cutoff + t_right * right_leg)).squaredNorm();
    if (d_cutoff <= d_left && d_cutoff <= d_right) {
      line.direction = -o1->direction;
      line.point = left_cutoff + r * inv_horizon * perp(line.direction);
      ++count;
      continue;
    }
    if (d_left <= d_right) {
      if (left_foreign) continue;
      line.direction = left_leg;
      line.point = left_cutoff + r * inv_horizon * perp(line.direction);
      ++count;
      continue;
    }
    if (right_foreign) continue;
    line.direction = -right_leg;
    line.point = right_cutoff + r * inv_horizon * perp(line.direction);
    ++count;
  }
  return count;
}

}  // namespace tcf::motion
