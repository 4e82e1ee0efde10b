#include "robot_agent/motion/obstacle_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "robot_agent/motion/linear_program.hpp"

namespace tcf::motion {

namespace {

// > 0 if c is left of the directed line a -> b.
double left_of(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return det2(a - c, b - a);
}

}  // namespace

int ObstacleSet::add(std::span<const Eigen::Vector2d> vertices_ccw) {
  const std::size_t n = vertices_ccw.size();
  if (n < 2) throw std::invalid_argument("ObstacleSet::add: an obstacle needs >= 2 vertices");
  for (std::size_t i = 0; i < n; ++i) {
    if ((vertices_ccw[(i + 1) % n] - vertices_ccw[i]).squaredNorm() <= 0.0) {
      throw std::invalid_argument("ObstacleSet::add: repeated consecutive vertex");
    }
  }
  const int first = vertex_count();
  for (std::size_t i = 0; i < n; ++i) {
    ObstacleVertex v;
    v.point = vertices_ccw[i];
    v.next = first + static_cast<int>((i + 1) % n);
    v.previous = first + static_cast<int>((i + n - 1) % n);
    v.direction = (vertices_ccw[(i + 1) % n] - vertices_ccw[i]).normalized();
    v.convex = n == 2 || left_of(vertices_ccw[(i + n - 1) % n], vertices_ccw[i],
                                 vertices_ccw[(i + 1) % n]) >= 0.0;
    vertices_.push_back(v);
  }
  polygon_first_.push_back(first);
  dirty_ = true;
  return first;
}

void ObstacleSet::clear() {
  vertices_.clear();
  polygon_first_.clear();
  boxes_.clear();
  nodes_.clear();
  root_ = -1;
  dirty_ = false;
}

void ObstacleSet::process() {
  nodes_.clear();
  std::vector<int> edges(vertices_.size());
  for (std::size_t i = 0; i < edges.size(); ++i) edges[i] = static_cast<int>(i);
  nodes_.reserve(2 * edges.size());
  root_ = build(edges);
  fill_nodes();
  make_boxes();
  dirty_ = false;
}

void ObstacleSet::fill_nodes() {
  for (Node& node : nodes_) {
    const ObstacleVertex& v1 = vertices_[static_cast<std::size_t>(node.vertex)];
    node.q1 = v1.point;
    node.q2 = vertices_[static_cast<std::size_t>(v1.next)].point;
    node.edge = node.q2 - node.q1;
    node.edge_sq = node.edge.squaredNorm();
    node.inv_edge_sq = 1.0 / node.edge_sq;
  }
}

void ObstacleSet::make_boxes() {
  // Over every vertex of each ring, the split points of the partition included.
  boxes_.clear();
  const bool each = polygon_first_.size() <= kBoxedPolygons;
  for (const int first : polygon_first_) {
    if (each || boxes_.empty()) {
      const Eigen::Vector2d& p = vertices_[static_cast<std::size_t>(first)].point;
      boxes_.push_back({p.x(), p.x(), p.y(), p.y()});
    }
    Box& b = boxes_.back();
    int v = first;
    do {
      const Eigen::Vector2d& p = vertices_[static_cast<std::size_t>(v)].point;
      b.min_x = std::min(b.min_x, p.x());
      b.max_x = std::max(b.max_x, p.x());
      b.min_y = std::min(b.min_y, p.y());
      b.max_y = std::max(b.max_y, p.y());
      v = vertices_[static_cast<std::size_t>(v)].next;
    } while (v != first);
  }
}

bool ObstacleSet::any_box_in_range(const Eigen::Vector2d& point, double range_sq) const {
  // An edge lies in its polygon's box, so it is no nearer than the box; the margin (1e-9
  // relative, about 1e-7 m^2 at 12 m) dwarfs the rounding of both distances (1e-12 m^2).
  const double limit = range_sq + 1e-9 * (range_sq + 1.0);
  for (const Box& b : boxes_) {
    const double dx = std::max(0.0, std::max(b.min_x - point.x(), point.x() - b.max_x));
    const double dy = std::max(0.0, std::max(b.min_y - point.y(), point.y() - b.max_y));
    if (dx * dx + dy * dy < limit) return true;
  }
  return false;
}

int ObstacleSet::build(const std::vector<int>& edges) {
  if (edges.empty()) return -1;
  // The splitting edge: the one whose line leaves the most balanced halves (fewest on the
  // larger side, then fewest on the smaller), counting an edge crossing it on both sides.
  using Score = std::pair<std::size_t, std::size_t>;
  std::size_t best = 0;
  Score best_score{edges.size(), edges.size()};
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const ObstacleVertex& a = vertices_[static_cast<std::size_t>(edges[i])];
    const Eigen::Vector2d& b = vertices_[static_cast<std::size_t>(a.next)].point;
    std::size_t left = 0, right = 0;
    for (std::size_t j = 0; j < edges.size(); ++j) {
      if (i == j) continue;
      const ObstacleVertex& c = vertices_[static_cast<std::size_t>(edges[j])];
      const double l1 = left_of(a.point, b, c.point);
      const double l2 = left_of(a.point, b, vertices_[static_cast<std::size_t>(c.next)].point);
      if (l1 >= -kRvoEpsilon && l2 >= -kRvoEpsilon) {
        ++left;
      } else if (l1 <= kRvoEpsilon && l2 <= kRvoEpsilon) {
        ++right;
      } else {
        ++left;
        ++right;
      }
      if (Score{std::max(left, right), std::min(left, right)} >= best_score) break;
    }
    const Score score{std::max(left, right), std::min(left, right)};
    if (score < best_score) {
      best_score = score;
      best = i;
    }
  }
  std::vector<int> left_edges, right_edges;
  left_edges.reserve(best_score.first);
  right_edges.reserve(best_score.first);
  const int split = edges[best];
  const Eigen::Vector2d a = vertices_[static_cast<std::size_t>(split)].point;
  const Eigen::Vector2d b =
      vertices_[static_cast<std::size_t>(vertices_[static_cast<std::size_t>(split)].next)].point;
  for (std::size_t j = 0; j < edges.size(); ++j) {
    if (j == best) continue;
    const int e = edges[j];
    const int e2 = vertices_[static_cast<std::size_t>(e)].next;
    const Eigen::Vector2d c1 = vertices_[static_cast<std::size_t>(e)].point;
    const Eigen::Vector2d c2 = vertices_[static_cast<std::size_t>(e2)].point;
    const double l1 = left_of(a, b, c1);
    const double l2 = left_of(a, b, c2);
    if (l1 >= -kRvoEpsilon && l2 >= -kRvoEpsilon) {
      left_edges.push_back(e);
    } else if (l1 <= kRvoEpsilon && l2 <= kRvoEpsilon) {
      right_edges.push_back(e);
    } else {
      // Split edge e where it crosses the line: a new (convex, straight) vertex between.
      const double t = det2(b - a, c1 - a) / det2(b - a, c1 - c2);
      ObstacleVertex mid;
      mid.point = c1 + t * (c2 - c1);
      mid.direction = vertices_[static_cast<std::size_t>(e)].direction;
      mid.next = e2;
      mid.previous = e;
      mid.convex = true;
      const int m = vertex_count();
      vertices_.push_back(mid);
      vertices_[static_cast<std::size_t>(e)].next = m;
      vertices_[static_cast<std::size_t>(e2)].previous = m;
      (l1 > 0.0 ? left_edges : right_edges).push_back(e);
      (l1 > 0.0 ? right_edges : left_edges).push_back(m);
    }
  }
  const int node = static_cast<int>(nodes_.size());
  nodes_.push_back({});
  nodes_.back().vertex = split;
  const int l = build(left_edges);
  const int r = build(right_edges);
  nodes_[static_cast<std::size_t>(node)].left = l;
  nodes_[static_cast<std::size_t>(node)].right = r;
  return node;
}

void ObstacleSet::neighbors(const Eigen::Vector2d& point, double range_sq,
                            std::vector<Neighbor>& out) const {
  out.clear();
  if (root_ >= 0 && any_box_in_range(point, range_sq)) query(root_, point, range_sq, out);
}

void ObstacleSet::query(int node_index, const Eigen::Vector2d& p, double range_sq,
                        std::vector<Neighbor>& out) const {
  if (node_index < 0) return;
  const Node& node = nodes_[static_cast<std::size_t>(node_index)];
  const Eigen::Vector2d& q1 = node.q1;
  const Eigen::Vector2d& q2 = node.q2;
  const Eigen::Vector2d& edge = node.edge;
  const double side = det2(q1 - p, edge);  // left_of(q1, q2, p)
  query(side >= 0.0 ? node.left : node.right, p, range_sq, out);
  const double edge_sq = node.edge_sq;
  if (side * side / edge_sq >= range_sq) return;  // the far side is out of range
  if (side < 0.0) {
    // Outside this edge (right of it), so it can be seen: keep it if the segment is in range.
    const double s = (p - q1).dot(edge) / edge_sq;
    const double d_sq = s < 0.0   ? (p - q1).squaredNorm()
                        : s > 1.0 ? (p - q2).squaredNorm()
                                  : (p - (q1 + s * edge)).squaredNorm();
    if (d_sq < range_sq) {
      out.push_back({d_sq, node.vertex});
      for (std::size_t i = out.size() - 1; i > 0 && d_sq < out[i - 1].dist_sq; --i) {
        std::swap(out[i], out[i - 1]);
      }
    }
  }
  query(side >= 0.0 ? node.right : node.left, p, range_sq, out);
}

bool ObstacleSet::visible(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                          double radius_m) const {
  const Eigen::Vector2d ab = b - a;
  const Sweep sweep{a, b, ab, 1.0 / ab.squaredNorm(), radius_m * radius_m};
  return visible(root_, sweep);
}

bool ObstacleSet::visible(int node_index, const Sweep& w) const {
  if (node_index < 0) return true;
  const Node& node = nodes_[static_cast<std::size_t>(node_index)];
  const Eigen::Vector2d& q1 = node.q1;
  const Eigen::Vector2d& q2 = node.q2;
  const double a_left = det2(q1 - w.a, node.edge);  // left_of(q1, q2, a)
  const double b_left = det2(q1 - w.b, node.edge);
  const double inv_edge_sq = node.inv_edge_sq;
  const double r_sq = w.r_sq;
  const bool clear_of_line =
      a_left * a_left * inv_edge_sq >= r_sq && b_left * b_left * inv_edge_sq >= r_sq;
  if (a_left >= 0.0 && b_left >= 0.0) {
    return visible(node.left, w) && (clear_of_line || visible(node.right, w));
  }
  if (a_left <= 0.0 && b_left <= 0.0) {
    return visible(node.right, w) && (clear_of_line || visible(node.left, w));
  }
  if (a_left >= 0.0 && b_left <= 0.0) {
    // Leaving through the edge's line from its inside: it cannot block.
    return visible(node.left, w) && visible(node.right, w);
  }
  // Entering from outside: blocked unless the edge lies entirely to one side of the segment's
  // line, farther than the radius.
  const double e1 = det2(w.a - q1, w.ab);  // left_of(a, b, q1)
  const double e2 = det2(w.a - q2, w.ab);
  const double inv_q_sq = w.inv_ab_sq;
  return e1 * e2 >= 0.0 && e1 * e1 * inv_q_sq > r_sq && e2 * e2 * inv_q_sq > r_sq &&
         visible(node.left, w) && visible(node.right, w);
}

double polygon_distance(std::span<const Eigen::Vector2d> polygon, const Eigen::Vector2d& p) {
  const std::size_t n = polygon.size();
  double best_sq = std::numeric_limits<double>::infinity();
  bool inside = false;
  const std::size_t edges = n == 2 ? 1 : n;
  for (std::size_t i = 0; i < edges; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    const Eigen::Vector2d ab = b - a;
    const double s = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best_sq = std::min(best_sq, (p - (a + s * ab)).squaredNorm());
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * ab.x() / ab.y()) {
      inside = !inside;  // crossing number
    }
  }
  return n >= 3 && inside ? 0.0 : std::sqrt(best_sq);
}

}  // namespace tcf::motion
