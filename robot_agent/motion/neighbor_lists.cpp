#include "robot_agent/motion/neighbor_lists.hpp"

#include <algorithm>
#include <stdexcept>

namespace tcf::motion {

namespace {
// Far above the rounding of positions and distances (1e-12 m at 1 km), far below any skin.
constexpr double kMargin_m = 1e-6;
}  // namespace

NeighborLists::NeighborLists(double skin_m) : skin_m_(skin_m) {
  if (!(skin_m >= 1e3 * kMargin_m)) throw std::invalid_argument("NeighborLists: skin < 1 mm");
  const double limit = 0.5 * skin_m - kMargin_m;
  move_limit_sq_ = limit * limit;
}

bool NeighborLists::stale(std::span<const Eigen::Vector2d> points) const {
  if (points.size() != built_at_.size()) return true;
  for (std::size_t i = 0; i < points.size(); ++i) {
    // Written so that a NaN position rebuilds too.
    if (!((points[i] - built_at_[i]).squaredNorm() <= move_limit_sq_)) return true;
  }
  return false;
}

void NeighborLists::begin_rebuild(std::span<const Eigen::Vector2d> points) {
  built_at_.assign(points.begin(), points.end());
  lists_.resize(points.size());
}

void NeighborLists::rebuild(int i, const KdTree& tree, std::span<const Eigen::Vector2d> points,
                            double radius_m) {
  // Why this is a superset later: j left out was at least radius + skin away; while neither
  // moved more than skin / 2 - margin, it is still farther than radius + 2 margin, so its
  // squared distance, rounded, is not below radius^2 and no exact query would return it.
  std::vector<int>& list = lists_[static_cast<std::size_t>(i)];
  list.clear();
  tree.within(points[static_cast<std::size_t>(i)], radius_m + skin_m_, [&](int j, double) {
    if (j != i) list.push_back(j);
  });
}

void NeighborLists::rebuild_all_pairs(std::span<const Eigen::Vector2d> points,
                                      std::span<const double> radii_m) {
  const std::size_t n = points.size();
  std::vector<double> reach_sq(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double reach = radii_m[i] + skin_m_;
    reach_sq[i] = reach * reach;  // KdTree::within's bound
    lists_[i].resize(n);          // room for every point; cut to the count below
  }
  std::vector<std::size_t> count(n, 0);
  // Each pair once, its squared distance as KdTree::within computes it (the same bits both
  // ways round); appended without a branch: the slot is written, the count moves on or not.
  for (std::size_t i = 0; i < n; ++i) {
    const double qx = points[i].x(), qy = points[i].y();
    int* const list_i = lists_[i].data();
    std::size_t m = count[i];
    for (std::size_t j = i + 1; j < n; ++j) {
      const double dx = points[j].x() - qx;
      const double dy = points[j].y() - qy;
      const double d2 = dx * dx + dy * dy;
      list_i[m] = static_cast<int>(j);
      m += static_cast<std::size_t>(d2 < reach_sq[i]);
      lists_[j][count[j]] = static_cast<int>(i);
      count[j] += static_cast<std::size_t>(d2 < reach_sq[j]);
    }
    count[i] = m;
    lists_[i].resize(m);
  }
}

int NeighborLists::nearest(int i, std::span<const Eigen::Vector2d> points, double radius_m,
                           int max_k, KdTree::Neighbor* out,
                           std::vector<KdTree::Neighbor>& scratch) {
  if (max_k <= 0) return 0;
  std::vector<int>& list = lists_[static_cast<std::size_t>(i)];
  const std::size_t n = list.size();
  if (scratch.size() < n) scratch.resize(n);
  KdTree::Neighbor* within = scratch.data();
  int* entries = list.data();
  const double qx = points[static_cast<std::size_t>(i)].x();
  const double qy = points[static_cast<std::size_t>(i)].y();
  const double r2 = radius_m * radius_m;
  // The list starts with last query's points within the radius in (distance, index) order,
  // so those within now arrive nearly sorted: insertion costs about one comparison each. The
  // others are compacted in place behind, in their order. The squared distance is the same
  // expression as KdTree's, so bit for bit the same.
  std::size_t m = 0, rest = 0;
  for (std::size_t p = 0; p < n; ++p) {
    const int j = entries[p];
    const double dx = points[static_cast<std::size_t>(j)].x() - qx;
    const double dy = points[static_cast<std::size_t>(j)].y() - qy;
    const KdTree::Neighbor x{dx * dx + dy * dy, j};
    if (!(x.dist_sq < r2)) {
      entries[rest++] = j;
      continue;
    }
    std::size_t q = m++;
    for (; q > 0 && precedes(x, within[q - 1]); --q) within[q] = within[q - 1];
    within[q] = x;
  }
  // Next query's order: those within, sorted, then the rest.
  std::copy_backward(entries, entries + rest, entries + n);
  for (std::size_t p = 0; p < m; ++p) entries[p] = within[p].index;
  const int count = static_cast<int>(std::min(m, static_cast<std::size_t>(max_k)));
  std::copy(within, within + count, out);
  return count;
}

}  // namespace tcf::motion
