#pragma once
// Verlet neighbour lists for the all-agents step (CrowdPlanner::compute_velocities): each
// agent keeps the points that were within its search radius plus a skin when the lists were
// built; until some point has moved more than half the skin, those are a superset of the
// points within the radius, so the k nearest among them are exactly the k nearest of all.
// A list is kept in the (distance, index) order of its last query, so the next query, with
// distances that changed little, sorts it in about one comparison per entry.
#include <Eigen/Core>
#include <span>
#include <vector>

#include "robot_agent/motion/kd_tree.hpp"

namespace tcf::motion {

class NeighborLists {
 public:
  /// skin_m > 0: the extra radius of a list; larger means rarer rebuilds, longer lists.
  explicit NeighborLists(double skin_m);

  double skin() const { return skin_m_; }
  /// Must the lists be rebuilt before querying `points`: never built, another point count,
  /// or some point moved more than half the skin (less a margin far above rounding) since?
  bool stale(std::span<const Eigen::Vector2d> points) const;
  /// Starts a rebuild: remembers `points` as the build positions. Then rebuild(i) for every i.
  void begin_rebuild(std::span<const Eigen::Vector2d> points);
  /// Point i's list: every other point closer than radius_m + skin (tree built over `points`,
  /// the positions given to begin_rebuild). Safe in parallel for distinct i.
  void rebuild(int i, const KdTree& tree, std::span<const Eigen::Vector2d> points, double radius_m);
  /// Every point's list at once (after begin_rebuild), point i's with radius radii_m[i], by
  /// comparing all pairs: for a few hundred points cheaper than a tree query per point and
  /// free of its data-dependent branches. The same lists as rebuild() (in ascending index
  /// order instead of the tree's; the order of a list changes no query result).
  void rebuild_all_pairs(std::span<const Eigen::Vector2d> points, std::span<const double> radii_m);
  /// The up to max_k points nearest to points[i] with distance < radius_m (radius_m at most
  /// the one of its rebuild), the least by (squared distance, index), sorted so: exactly
  /// KdTree::nearest_among over all points. `scratch` holds at least the list's length.
  int nearest(int i, std::span<const Eigen::Vector2d> points, double radius_m, int max_k,
              KdTree::Neighbor* out, std::vector<KdTree::Neighbor>& scratch);

 private:
  double skin_m_;
  double move_limit_sq_;  ///< (skin / 2 - margin)^2
  std::vector<Eigen::Vector2d> built_at_;
  std::vector<std::vector<int>> lists_;
};

}  // namespace tcf::motion
