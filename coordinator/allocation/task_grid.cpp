// TaskGrid (see task_grid.hpp).
#include "coordinator/allocation/task_grid.hpp"

namespace tcf::alloc {

TaskGrid::TaskGrid(const AllocationProblem& problem, int expected)
    : cell_of_(problem.task_count(), 0),
      slot_(problem.task_count(), -1),
      item_(problem.task_count(), -1) {
  const int n = problem.task_count();
  if (n > 0) {
    min_x_ = max_x_ = problem.task_x(0);
    min_y_ = max_y_ = problem.task_y(0);
  }
  for (int j = 1; j < n; ++j) {
    min_x_ = std::min(min_x_, problem.task_x(j));
    max_x_ = std::max(max_x_, problem.task_x(j));
    min_y_ = std::min(min_y_, problem.task_y(j));
    max_y_ = std::max(max_y_, problem.task_y(j));
  }
  const double w = max_x_ - min_x_, h = max_y_ - min_y_;
  const double cells = std::max(1.0, expected / 2.0);
  cell_ = std::max({std::sqrt(w * h / cells), std::max(w, h) / cells, 1e-6});
  columns_ = static_cast<int>(std::floor(w / cell_)) + 1;
  rows_ = static_cast<int>(std::floor(h / cell_)) + 1;
  cells_.resize(static_cast<std::size_t>(columns_) * rows_);
  for (int j = 0; j < n; ++j) {
    cell_of_[j] = row(problem.task_y(j)) * columns_ + column(problem.task_x(j));
  }
}

void TaskGrid::insert(int task) {
  if (slot_[task] >= 0) return;
  std::vector<int>& cell = cells_[cell_of_[task]];
  slot_[task] = static_cast<int>(cell.size());
  cell.push_back(task);
  item_[task] = static_cast<int>(items_.size());
  items_.push_back(task);
}

void TaskGrid::erase(int task) {
  const int k = slot_[task];
  if (k < 0) return;
  std::vector<int>& cell = cells_[cell_of_[task]];
  slot_[cell.back()] = k;
  cell[k] = cell.back();
  cell.pop_back();
  slot_[task] = -1;
  item_[items_.back()] = item_[task];
  items_[item_[task]] = items_.back();
  items_.pop_back();
  item_[task] = -1;
}

}  // namespace tcf::alloc
