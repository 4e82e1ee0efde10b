#include "robot_agent/motion/kd_tree.hpp"

#include <algorithm>
#include <numeric>

namespace tcf::motion {

namespace {
// Distance of the farthest of the first k results; its slot goes to `worst`.
double worst_of(const KdTree::Neighbor* out, int k, int& worst) {
  worst = 0;
  for (int j = 1; j < k; ++j) {
    if (out[j].dist_sq > out[worst].dist_sq) worst = j;
  }
  return out[worst].dist_sq;
}
}  // namespace

KdTree::Box KdTree::bounds(const int* begin, const int* end,
                           std::span<const Eigen::Vector2d> points) {
  const Eigen::Vector2d& p0 = points[static_cast<std::size_t>(*begin)];
  Box b{p0.x(), p0.x(), p0.y(), p0.y()};
  for (const int* it = begin + 1; it < end; ++it) {
    const Eigen::Vector2d& p = points[static_cast<std::size_t>(*it)];
    b.min_x = std::min(b.min_x, p.x());
    b.max_x = std::max(b.max_x, p.x());
    b.min_y = std::min(b.min_y, p.y());
    b.max_y = std::max(b.max_y, p.y());
  }
  return b;
}

void KdTree::build(std::span<const Eigen::Vector2d> points) {
  const int n = static_cast<int>(points.size());
  index_.resize(points.size());
  std::iota(index_.begin(), index_.end(), 0);
  nodes_.clear();
  leaves_.clear();
  leaf_box_.clear();
  xs_.resize(points.size());
  ys_.resize(points.size());
  slot_.resize(points.size());
  if (n == 0) return;
  root_box_ = bounds(index_.data(), index_.data() + n, points);
  root_ = build_range(0, n, root_box_, points);
  for (std::size_t i = 0; i < index_.size(); ++i) {
    const Eigen::Vector2d& p = points[static_cast<std::size_t>(index_[i])];
    xs_[i] = p.x();
    ys_[i] = p.y();
    slot_[static_cast<std::size_t>(index_[i])] = static_cast<int>(i);
  }
}

void KdTree::refit(std::span<const Eigen::Vector2d> points) {
  if (points.size() != index_.size()) {
    build(points);
    return;
  }
  if (index_.empty()) return;
  for (std::size_t i = 0; i < index_.size(); ++i) {
    const Eigen::Vector2d& p = points[static_cast<std::size_t>(index_[i])];
    xs_[i] = p.x();
    ys_[i] = p.y();
  }
  auto merge = [](const Box& a, const Box& b) {
    return Box{std::min(a.min_x, b.min_x), std::max(a.max_x, b.max_x), std::min(a.min_y, b.min_y),
               std::max(a.max_y, b.max_y)};
  };
  const int* slots = index_.data();
  for (std::size_t l = 0; l < leaves_.size(); ++l) {
    leaf_box_[l] = bounds(slots + leaves_[l].begin, slots + leaves_[l].end, points);
  }
  // Nodes are stored parent before children: walk backwards so children are done first.
  for (std::size_t n = nodes_.size(); n-- > 0;) {
    Node& node = nodes_[n];
    for (int c = 0; c < 2; ++c) {
      const int code = node.child[c];
      node.box[c] = code < 0 ? leaf_box_[static_cast<std::size_t>(~code)]
                             : merge(nodes_[static_cast<std::size_t>(code)].box[0],
                                     nodes_[static_cast<std::size_t>(code)].box[1]);
    }
  }
  root_box_ = root_ < 0 ? leaf_box_[static_cast<std::size_t>(~root_)]
                        : merge(nodes_[static_cast<std::size_t>(root_)].box[0],
                                nodes_[static_cast<std::size_t>(root_)].box[1]);
}

int KdTree::build_range(int begin, int end, const Box& box,
                        std::span<const Eigen::Vector2d> points) {
  if (end - begin <= kLeafSize) {
    leaves_.push_back({begin, end});
    leaf_box_.push_back(box);
    return ~static_cast<int>(leaves_.size() - 1);
  }
  const int axis = (box.max_x - box.min_x) >= (box.max_y - box.min_y) ? 0 : 1;
  const int mid = begin + (end - begin) / 2;
  int* data = index_.data();
  std::nth_element(data + begin, data + mid, data + end, [&](int a, int b) {
    const double ca = points[static_cast<std::size_t>(a)][axis];
    const double cb = points[static_cast<std::size_t>(b)][axis];
    return ca < cb || (ca == cb && a < b);
  });
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back({});
  const Box left = bounds(data + begin, data + mid, points);
  const Box right = bounds(data + mid, data + end, points);
  const int left_code = build_range(begin, mid, left, points);
  const int right_code = build_range(mid, end, right, points);
  nodes_[static_cast<std::size_t>(id)] = {{left, right}, {left_code, right_code}};
  return id;
}

int KdTree::nearest(const Eigen::Vector2d& query, int self, double radius_m, int max_k,
                    Neighbor* out) const {
  if (index_.empty() || max_k <= 0) return 0;
  const double qx = query.x(), qy = query.y();
  const int self_slot = self >= 0 ? slot_[static_cast<std::size_t>(self)] : -1;
  double bound = radius_m * radius_m;  // shrinks to the k-th distance once k are found
  int count = 0;
  int worst = 0;  // slot in out of the farthest kept neighbour, once full
  struct Entry {
    int code;
    double dist_sq;
  };
  Entry stack[128];
  int top = 0;
  stack[top++] = {root_, box_dist_sq(root_box_, qx, qy)};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.dist_sq >= bound) continue;
    if (e.code < 0) {
      scan_leaf(leaves_[static_cast<std::size_t>(~e.code)], qx, qy, self_slot, max_k, out, count,
                worst, bound);
      continue;
    }
    const Node& n = nodes_[static_cast<std::size_t>(e.code)];
    const double d0 = box_dist_sq(n.box[0], qx, qy);
    const double d1 = box_dist_sq(n.box[1], qx, qy);
    // Push the farther child first so the nearer one is searched first.
    const int near = d0 <= d1 ? 0 : 1;
    const double d_far = near == 0 ? d1 : d0;
    const double d_near = near == 0 ? d0 : d1;
    if (d_far < bound) stack[top++] = {n.child[1 - near], d_far};
    if (d_near < bound) stack[top++] = {n.child[near], d_near};
  }
  sort_neighbors(out, count);
  return count;
}

void KdTree::scan_leaf(const Leaf& leaf, double qx, double qy, int self_slot, int max_k,
                       Neighbor* out, int& count, int& worst, double& bound) const {
  for (int i = leaf.begin; i < leaf.end; ++i) {
    const double dx = xs_[static_cast<std::size_t>(i)] - qx;
    const double dy = ys_[static_cast<std::size_t>(i)] - qy;
    const double d2 = dx * dx + dy * dy;
    if (d2 >= bound || i == self_slot) continue;
    const int idx = index_[static_cast<std::size_t>(i)];
    if (count < max_k) {  // unsorted until full
      out[count++] = {d2, idx};
      if (count == max_k) bound = worst_of(out, max_k, worst);
    } else {  // replace the farthest kept one
      out[worst] = {d2, idx};
      bound = worst_of(out, max_k, worst);
    }
  }
}

void KdTree::sort_neighbors(Neighbor* out, int count) {
  for (int j = 1; j < count; ++j) {  // insertion sort by (distance, index); count is small
    const Neighbor x = out[j];
    int p = j;
    for (; p > 0 && (out[p - 1].dist_sq > x.dist_sq ||
                     (out[p - 1].dist_sq == x.dist_sq && out[p - 1].index > x.index));
         --p) {
      out[p] = out[p - 1];
    }
    out[p] = x;
  }
}

void KdTree::leaf_candidates(int l, double radius_m, std::vector<int>& out) const {
  out.clear();
  if (leaves_.empty()) return;
  const Box& box = leaf_box_[static_cast<std::size_t>(l)];
  const double r2 = radius_m * radius_m;
  thread_local std::vector<std::pair<double, int>> found;
  found.clear();
  int stack[128];
  int top = 0;
  if (box_box_dist_sq(box, root_box_) < r2) stack[top++] = root_;
  while (top > 0) {
    const int code = stack[--top];
    if (code < 0) {
      const int leaf = ~code;
      found.emplace_back(box_box_dist_sq(box, leaf_box_[static_cast<std::size_t>(leaf)]), leaf);
      continue;
    }
    const Node& n = nodes_[static_cast<std::size_t>(code)];
    for (int c = 0; c < 2; ++c) {
      if (box_box_dist_sq(box, n.box[c]) < r2) stack[top++] = n.child[c];
    }
  }
  std::sort(found.begin(), found.end());
  for (const auto& f : found) out.push_back(f.second);
}

int KdTree::nearest_in(std::span<const int> leaves, const Eigen::Vector2d& query, int self,
                       double radius_m, int max_k, Neighbor* out) const {
  if (max_k <= 0) return 0;
  const double qx = query.x(), qy = query.y();
  const int self_slot = self >= 0 ? slot_[static_cast<std::size_t>(self)] : -1;
  double bound = radius_m * radius_m;
  int count = 0, worst = 0;
  for (const int l : leaves) {
    if (box_dist_sq(leaf_box_[static_cast<std::size_t>(l)], qx, qy) >= bound) continue;
    scan_leaf(leaves_[static_cast<std::size_t>(l)], qx, qy, self_slot, max_k, out, count, worst,
              bound);
  }
  sort_neighbors(out, count);
  return count;
}

void KdTree::gather(std::span<const int> leaves, Candidates& out) const {
  std::size_t n = 0;
  for (const int l : leaves) {
    const Leaf& leaf = leaves_[static_cast<std::size_t>(l)];
    n += static_cast<std::size_t>(leaf.end - leaf.begin);
  }
  out.x.resize(n);
  out.y.resize(n);
  out.slot.resize(n);
  out.dist_sq.resize(n);
  out.pick.resize(n);
  std::size_t j = 0;
  for (const int l : leaves) {
    const Leaf& leaf = leaves_[static_cast<std::size_t>(l)];
    for (int i = leaf.begin; i < leaf.end; ++i, ++j) {
      out.x[j] = xs_[static_cast<std::size_t>(i)];
      out.y[j] = ys_[static_cast<std::size_t>(i)];
      out.slot[j] = i;
    }
  }
}

int KdTree::nearest_among(Candidates& c, const Eigen::Vector2d& query, int self, double radius_m,
                          int max_k, Neighbor* out) const {
  if (max_k <= 0) return 0;
  const double qx = query.x(), qy = query.y();
  const int self_slot = self >= 0 ? slot_[static_cast<std::size_t>(self)] : -1;
  const std::size_t n = c.x.size();
  const double* xs = c.x.data();
  const double* ys = c.y.data();
  double* d2s = c.dist_sq.data();
  for (std::size_t j = 0; j < n; ++j) {  // branch-free, vectorised
    const double dx = xs[j] - qx, dy = ys[j] - qy;
    d2s[j] = dx * dx + dy * dy;
  }
  // The points within the radius (but self), in scan order, without a branch per point.
  const double r2 = radius_m * radius_m;
  int* pick = c.pick.data();
  std::size_t m = 0;
  for (std::size_t j = 0; j < n; ++j) {
    pick[m] = static_cast<int>(j);
    m += static_cast<std::size_t>((d2s[j] < r2) & (c.slot[j] != self_slot));
  }
  // The k least by (distance, index), kept sorted by insertion: the same neighbours in the
  // same order as scan_leaf's k-best rule followed by sort_neighbors (they differ only when
  // two candidates at exactly the k-th distance compete for the last place: this keeps the
  // lower index, that the first scanned), without re-scanning for the farthest kept one.
  int count = 0;
  for (std::size_t p = 0; p < m; ++p) {
    const auto j = static_cast<std::size_t>(pick[p]);
    const Neighbor x{d2s[j], index_[static_cast<std::size_t>(c.slot[j])]};
    if (count == max_k && !precedes(x, out[count - 1])) continue;
    int q = count < max_k ? count++ : count - 1;
    for (; q > 0 && precedes(x, out[q - 1]); --q) out[q] = out[q - 1];
    out[q] = x;
  }
  return count;
}

}  // namespace tcf::motion
