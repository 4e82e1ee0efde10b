#pragma once
// A uniform grid over the task locations of an AllocationProblem holding a changing set of
// task indices, so that GrdTA (greedy.cpp) looks only at the tasks near a robot instead of
// all of them. Visiting order is irrelevant to its users: they break ties by index
// explicitly, so a grid search returns exactly what a full scan would.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "coordinator/allocation/problem.hpp"

namespace tcf::alloc {

class TaskGrid {
 public:
  /// Cells for about 2 tasks each when `expected` tasks are held, over the bounding box of
  /// all the problem's tasks; robot starts may lie outside it (queries clamp to it).
  TaskGrid(const AllocationProblem& problem, int expected);

  void insert(int task);
  void erase(int task);
  bool contains(int task) const { return slot_[task] >= 0; }
  int size() const { return static_cast<int>(items_.size()); }
  /// The held tasks, in no particular order.
  const std::vector<int>& items() const { return items_; }

  /// Calls visit(task) for every held task whose cell meets the square of half-side `reach`
  /// around (x, y); a superset of the tasks within distance `reach`.
  template <typename Visit>
  void visit_square(double x, double y, double reach, Visit&& visit) const {
    if (items_.empty()) return;
    const int x0 = column(x - reach), x1 = column(x + reach);
    const int y0 = row(y - reach), y1 = row(y + reach);
    if (static_cast<double>(x1 - x0 + 1) * (y1 - y0 + 1) > static_cast<double>(items_.size())) {
      for (int task : items_) visit(task);  // fewer tasks than cells to look at
      return;
    }
    for (int cy = y0; cy <= y1; ++cy) {
      for (int cx = x0; cx <= x1; ++cx) {
        for (int task : cells_[static_cast<std::size_t>(cy) * columns_ + cx]) visit(task);
      }
    }
  }

  /// Visits held tasks ring by ring around (x, y), nearest rings first. After each ring,
  /// bound() is asked for the largest distance still of interest: the search stops once every
  /// task left is farther (a task in ring r + 1 is at least r cell widths away; one cell is
  /// kept as slack against rounding at cell borders).
  template <typename Visit, typename Bound>
  void visit_rings(double x, double y, Visit&& visit, Bound&& bound) const {
    if (items_.empty()) return;
    const int cx = column(x), cy = row(y);
    // outside the box, the clamped cell's ring 0 may already be far: count from there.
    const double outside = std::max({min_x_ - x, x - max_x_, min_y_ - y, y - max_y_, 0.0});
    const int rings = std::max(columns_, rows_);
    for (int r = 0; r < rings; ++r) {
      for (int gy = cy - r; gy <= cy + r; ++gy) {
        if (gy < 0 || gy >= rows_) continue;
        const bool edge_row = gy == cy - r || gy == cy + r;
        for (int gx = cx - r; gx <= cx + r; gx += (edge_row || r == 0) ? 1 : 2 * r) {
          if (gx < 0 || gx >= columns_) continue;
          for (int task : cells_[static_cast<std::size_t>(gy) * columns_ + gx]) visit(task);
        }
      }
      if (std::max(outside * (1.0 - 1e-12), (r - 1) * cell_) > bound()) return;
    }
  }

 private:
  int column(double x) const {
    const double c = std::floor((x - min_x_) / cell_);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(columns_ - 1)));
  }
  int row(double y) const {
    const double c = std::floor((y - min_y_) / cell_);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(rows_ - 1)));
  }

  double min_x_ = 0.0, min_y_ = 0.0, max_x_ = 0.0, max_y_ = 0.0, cell_ = 1.0;
  int columns_ = 1, rows_ = 1;
  std::vector<std::vector<int>> cells_;
  std::vector<int> items_;
  std::vector<int> cell_of_;  // per task: its cell
  std::vector<int> slot_;     // per task: position in its cell, -1 when not held
  std::vector<int> item_;     // per task: position in items_
};

}  // namespace tcf::alloc
