#pragma once
// A 2-D k-d tree over agent positions for neighbour queries (rebuilt every planner step).
// Median splits along the longer side of each box; every internal node stores the boxes of
// both children, so a query decides where to descend without touching the children; leaf
// points are copied in tree order so a query reads contiguous memory.
#include <Eigen/Core>
#include <algorithm>
#include <span>
#include <utility>
#include <vector>

namespace tcf::motion {

class KdTree {
 public:
  /// One query result: squared distance (m^2) and the index of the point in build()'s input.
  struct Neighbor {
    double dist_sq = 0.0;
    int index = 0;
  };

  /// Points per leaf, >= 1.
  static constexpr int kLeafSize = 8;

  /// Builds over `points` (indices 0..n-1 refer to this span).
  void build(std::span<const Eigen::Vector2d> points);

  /// Keeps the tree's shape and recomputes every box for moved points (same count and
  /// indices as the last build). Queries stay exact; they only get slower as the shape ages.
  void refit(std::span<const Eigen::Vector2d> points);

  /// The up to `max_k` nearest points to `query` with distance < radius_m, excluding
  /// `self` (-1: none), sorted by distance. Returns the count written to out.
  int nearest(const Eigen::Vector2d& query, int self, double radius_m, int max_k,
              Neighbor* out) const;

  /// Batched queries: the tree's leaves (buckets of <= kLeafSize points in tree order).
  int leaf_count() const { return static_cast<int>(leaves_.size()); }
  /// Tree-order slots [first, second) of leaf l; order()[slot] is the point index.
  std::pair<int, int> leaf_slots(int l) const {
    const Leaf& leaf = leaves_[static_cast<std::size_t>(l)];
    return {leaf.begin, leaf.end};
  }
  /// The leaves whose box is closer than radius_m to the box of leaf l, nearest first.
  void leaf_candidates(int l, double radius_m, std::vector<int>& out) const;
  /// nearest() over the given leaves only: exact for a query point in leaf l when `leaves`
  /// came from leaf_candidates(l, r) with r >= radius_m. The traversal is shared by the
  /// points of one leaf.
  int nearest_in(std::span<const int> leaves, const Eigen::Vector2d& query, int self,
                 double radius_m, int max_k, Neighbor* out) const;

  /// The points of some leaves copied out in scan order (leaf by leaf, tree order within a
  /// leaf), for the queries of one leaf's points: contiguous, so distances vectorise.
  struct Candidates {
    std::vector<double> x, y, dist_sq;
    std::vector<int> slot;  ///< tree-order slot of each point
    std::vector<int> pick;  ///< query scratch: the points within the radius
  };
  /// Fills `out` with the points of `leaves` (as from leaf_candidates).
  void gather(std::span<const int> leaves, Candidates& out) const;
  /// The up to max_k points of `candidates` nearest to `query` (distance < radius_m, not
  /// `self`), the least by (distance, index), sorted so: nearest_in()'s result, neighbour for
  /// neighbour, unless two points at exactly the k-th distance compete for the last place
  /// (nearest_in keeps the one it scanned first, this the lower index).
  int nearest_among(Candidates& candidates, const Eigen::Vector2d& query, int self, double radius_m,
                    int max_k, Neighbor* out) const;

  /// Calls visit(index, dist_sq) for every point with distance < radius_m (any order).
  template <typename Visit>
  void within(const Eigen::Vector2d& query, double radius_m, Visit&& visit) const;

  /// Point indices in tree (spatially coherent) order.
  const std::vector<int>& order() const { return index_; }
  std::size_t size() const { return index_.size(); }

 private:
  struct Box {
    double min_x, max_x, min_y, max_y;
  };
  /// Internal node: the boxes of its two children and their codes (>= 0: internal node,
  /// < 0: leaf ~code).
  struct Node {
    Box box[2];
    int child[2];
  };
  struct Leaf {
    int begin, end;  ///< range in index_/xs_/ys_
  };
  int build_range(int begin, int end, const Box& box, std::span<const Eigen::Vector2d> points);
  static Box bounds(const int* begin, const int* end, std::span<const Eigen::Vector2d> points);
  static double box_box_dist_sq(const Box& a, const Box& b) {
    const double dx = std::max(0.0, std::max(b.min_x - a.max_x, a.min_x - b.max_x));
    const double dy = std::max(0.0, std::max(b.min_y - a.max_y, a.min_y - b.max_y));
    return dx * dx + dy * dy;
  }
  /// Scans one leaf into the k-best list `out` (see nearest()).
  void scan_leaf(const Leaf& leaf, double qx, double qy, int self_slot, int max_k, Neighbor* out,
                 int& count, int& worst, double& bound) const;
  static void sort_neighbors(Neighbor* out, int count);
  static double box_dist_sq(const Box& b, double x, double y) {
    const double dx = std::max(0.0, std::max(b.min_x - x, x - b.max_x));
    const double dy = std::max(0.0, std::max(b.min_y - y, y - b.max_y));
    return dx * dx + dy * dy;
  }

  std::vector<Node> nodes_;
  std::vector<Leaf> leaves_;
  std::vector<Box> leaf_box_;  ///< box of each leaf
  int root_ = 0;               ///< code of the root
  Box root_box_{};
  std::vector<int> index_;  ///< tree order -> point index
  std::vector<int> slot_;   ///< point index -> tree order
  std::vector<double> xs_, ys_;
};

/// The order of query results: by squared distance, then index.
inline bool precedes(const KdTree::Neighbor& a, const KdTree::Neighbor& b) {
  return a.dist_sq < b.dist_sq || (a.dist_sq == b.dist_sq && a.index < b.index);
}

template <typename Visit>
void KdTree::within(const Eigen::Vector2d& query, double radius_m, Visit&& visit) const {
  if (index_.empty()) return;
  const double r2 = radius_m * radius_m;
  const double qx = query.x(), qy = query.y();
  if (box_dist_sq(root_box_, qx, qy) >= r2) return;
  int stack[128];
  int top = 0;
  stack[top++] = root_;
  while (top > 0) {
    const int code = stack[--top];
    if (code < 0) {
      const Leaf& leaf = leaves_[static_cast<std::size_t>(~code)];
      for (int i = leaf.begin; i < leaf.end; ++i) {
        const double dx = xs_[static_cast<std::size_t>(i)] - qx;
        const double dy = ys_[static_cast<std::size_t>(i)] - qy;
        const double d2 = dx * dx + dy * dy;
        if (d2 < r2) visit(index_[static_cast<std::size_t>(i)], d2);
      }
      continue;
    }
    const Node& n = nodes_[static_cast<std::size_t>(code)];
    for (int c = 0; c < 2; ++c) {
      if (box_dist_sq(n.box[c], qx, qy) < r2) stack[top++] = n.child[c];
    }
  }
}

}  // namespace tcf::motion
