#pragma once
// Static polygonal obstacles for ORCA, organised as in van den Berg et al.'s RVO2 library: a
// polygon is a ring of vertices, each with its successor and predecessor, the unit direction
// of the edge to its successor and whether the polygon is convex there; a binary space
// partition of the edges (each node splits the plane by one edge's line, edges crossing it
// are split in two) answers "which edges are within range of this point, seen from outside"
// and "can a disc of radius r move along this segment".
#include <Eigen/Core>
#include <span>
#include <vector>

namespace tcf::motion {

/// RVO2's RVO_EPSILON: the collinear tolerance of the obstacle partition and of ORCA's
/// "already covered" test of obstacle lines.
inline constexpr double kRvoEpsilon = 1e-5;

/// One polygon vertex and the edge from it to its successor.
struct ObstacleVertex {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  ///< unit, towards next's point
  int next = -1, previous = -1;                          ///< indices of the ring
  bool convex = true;  ///< the interior angle here is at most pi (segments: always)
};

class ObstacleSet {
 public:
  /// An edge (by its first vertex) within range of a query point.
  struct Neighbor {
    double dist_sq;  ///< squared distance from the point to the edge segment
    int vertex;
  };

  /// Adds a polygon, vertices counter-clockwise (RVO2 convention: the inside is an obstacle;
  /// clockwise makes the outside one), or a line segment of 2 vertices (blocks both sides).
  /// Returns the index of its first vertex. Throws std::invalid_argument for < 2 vertices or
  /// repeated consecutive vertices. Takes effect at the next process().
  int add(std::span<const Eigen::Vector2d> vertices_ccw);
  /// Builds the edge partition over every polygon added so far (O(E^2) worst case in the
  /// number of edges E, a few ms for a thousand edges).
  void process();
  void clear();
  bool empty() const { return vertices_.empty(); }
  /// Added since the last process().
  bool dirty() const { return dirty_; }
  int vertex_count() const { return static_cast<int>(vertices_.size()); }
  const ObstacleVertex& vertex(int i) const { return vertices_[static_cast<std::size_t>(i)]; }

  /// Edges closer than sqrt(range_sq) to `point` that `point` lies strictly outside of (right
  /// of the directed edge), nearest first (ties: in partition order), appended to `out` after
  /// clearing it.
  void neighbors(const Eigen::Vector2d& point, double range_sq, std::vector<Neighbor>& out) const;
  /// RVO2's queryVisibility: true if a disc of radius `radius_m` can move from a to b
  /// without entering an obstacle.
  bool visible(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius_m) const;

 private:
  /// A partition node with its splitting edge copied in (q1 -> q2, |q2 - q1|^2 and its
  /// inverse), so a query reads one node instead of two vertices and divides less.
  struct Node {
    Eigen::Vector2d q1 = Eigen::Vector2d::Zero(), q2 = Eigen::Vector2d::Zero();
    Eigen::Vector2d edge = Eigen::Vector2d::Zero();  ///< q2 - q1
    double edge_sq = 0.0, inv_edge_sq = 0.0;
    int vertex = -1, left = -1, right = -1;
  };
  struct Box {
    double min_x, max_x, min_y, max_y;
  };
  /// Up to this many polygons the range query first tests their boxes (most agents are out
  /// of range of all of them); more share one box.
  static constexpr std::size_t kBoxedPolygons = 8;
  int build(const std::vector<int>& edges);
  void fill_nodes();
  void make_boxes();
  /// Can any edge be closer than sqrt(range_sq) to point? false only when every box is
  /// farther by a margin far above rounding, so the partition query would find nothing.
  bool any_box_in_range(const Eigen::Vector2d& point, double range_sq) const;
  void query(int node, const Eigen::Vector2d& point, double range_sq,
             std::vector<Neighbor>& out) const;
  /// A visibility query: a disc of squared radius r_sq moving from a to b (ab = b - a).
  struct Sweep {
    Eigen::Vector2d a, b, ab;
    double inv_ab_sq, r_sq;
  };
  bool visible(int node, const Sweep& sweep) const;

  std::vector<ObstacleVertex> vertices_;
  std::vector<int> polygon_first_;  ///< first vertex of each added polygon
  std::vector<Box> boxes_;          ///< of each polygon (<= kBoxedPolygons), else of all
  std::vector<Node> nodes_;
  int root_ = -1;
  bool dirty_ = false;
};

/// Distance from `point` to the polygon (0 inside a polygon of >= 3 vertices; for 2 vertices
/// the distance to the segment). For the obstacle-clearance audit.
double polygon_distance(std::span<const Eigen::Vector2d> polygon, const Eigen::Vector2d& point);

}  // namespace tcf::motion
