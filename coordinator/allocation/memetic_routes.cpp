#include "coordinator/allocation/memetic_routes.hpp"

namespace tcf::alloc::memetic {

Routes::Routes(const AllocationProblem& problem)
    : problem_(problem),
      return_(problem.return_to_start()),
      task_count_(problem.task_count()),
      width_(problem.task_count() + problem.robot_count() + 1),
      route_of_(problem.task_count(), -1),
      position_of_(problem.task_count(), -1),
      prefix_(problem.robot_count()),
      constrained_(problem.task_count(), 0),
      constrained_before_(problem.robot_count(), std::vector<int>(1, 0)),
      usage_(problem.robot_count(), 0.0) {
  solution_.sequences.assign(problem.robot_count(), {});
  const int n = task_count_, m = problem.robot_count();
  for (int t = 0; t < n; ++t) {
    constrained_[t] = !problem.prerequisites(t).empty() || !problem.dependants(t).empty();
  }
  const int classes = problem.class_count();
  legs_.assign(classes, std::vector<double>(static_cast<std::size_t>(width_) * width_, 0.0));
  for (int c = 0; c < classes; ++c) {
    std::vector<double>& legs = legs_[c];
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) legs[a * width_ + b] = problem.class_task_distance(c, a, b);
    }
  }
  for (int r = 0; r < m; ++r) {
    std::vector<double>& legs = legs_[problem.robot_class(r)];
    for (int t = 0; t < n; ++t) {
      legs[(n + r) * width_ + t] = problem.start_distance(r, t);
      legs[t * width_ + n + r] = problem.start_distance(r, t);
    }
  }
  if (classes > 1) class_prefix_.assign(classes, std::vector<std::vector<double>>(m));
}

void Routes::assign(const std::vector<std::vector<int>>& sequences) {
  std::fill(route_of_.begin(), route_of_.end(), -1);
  std::fill(position_of_.begin(), position_of_.end(), -1);
  solution_.sequences = sequences;
  for (int r = 0; r < route_count(); ++r) refresh(r);
}

void Routes::refresh(int r) {
  const std::vector<int>& seq = solution_.sequences[r];
  std::vector<double>& prefix = prefix_[r];
  prefix.resize(seq.size());
  std::vector<int>& before = constrained_before_[r];
  before.resize(seq.size() + 1);
  before[0] = 0;
  double cost = 0.0;
  int from = start_node(r);
  for (int k = 0; k < static_cast<int>(seq.size()); ++k) {
    cost += leg(r, from, seq[k]) + problem_.task_cost(seq[k]);  // eq. 3.8
    prefix[k] = cost;
    before[k + 1] = before[k] + constrained_[seq[k]];
    route_of_[seq[k]] = r;
    position_of_[seq[k]] = k;
    from = seq[k];
  }
  usage_[r] = cost + leg(r, from, end_node(r));  // eq. 3.10
  for (int c = 0; c < static_cast<int>(class_prefix_.size()); ++c) {
    std::vector<double>& other = class_prefix_[c][r];
    other.resize(seq.size());
    double sum = 0.0;
    for (int k = 0; k < static_cast<int>(seq.size()); ++k) {
      if (k > 0) sum += legs_[c][seq[k - 1] * width_ + seq[k]];
      sum += problem_.task_cost(seq[k]);
      other[k] = sum;
    }
  }
  allocated_ = 0;
  for (const auto& s : solution_.sequences) allocated_ += static_cast<int>(s.size());
}

double Routes::assemble_cost(int robot, std::span<const Piece> pieces) const {
  double cost = 0.0;
  int previous = start_node(robot);
  for (const Piece& p : pieces) {
    if (p.first > p.last) continue;
    const std::vector<int>& seq = solution_.sequences[p.route];
    const int in = p.reversed ? seq[p.last] : seq[p.first];
    cost += leg(robot, previous, in) + inner_as(robot, p.route, p.first, p.last);
    previous = p.reversed ? seq[p.first] : seq[p.last];
  }
  return cost + leg(robot, previous, end_node(robot));
}

void Routes::assemble(std::span<const Piece> pieces, std::vector<int>& out) const {
  out.clear();
  for (const Piece& p : pieces) {
    if (p.first > p.last) continue;
    const std::vector<int>& seq = solution_.sequences[p.route];
    if (p.reversed) {
      for (int k = p.last; k >= p.first; --k) out.push_back(seq[k]);
    } else {
      for (int k = p.first; k <= p.last; ++k) out.push_back(seq[k]);
    }
  }
}

bool Routes::allowed(int robot, std::span<const Piece> pieces) const {
  for (const Piece& p : pieces) {
    if (p.route == robot) continue;
    const std::vector<int>& seq = solution_.sequences[p.route];
    for (int k = p.first; k <= p.last; ++k) {
      if (!problem_.allowed(robot, seq[k])) return false;
    }
  }
  return true;
}

bool Routes::keeps_constrained_order(int robot, std::span<const Piece> pieces) const {
  int last = -1;  // last position of this route's own constrained tasks placed so far
  for (const Piece& p : pieces) {
    const int count = constrained_count(p.route, p.first, p.last);
    if (count == 0) continue;
    if (p.route != robot || (p.reversed && count > 1) || p.first <= last) return false;
    last = p.last;
  }
  return true;
}

void Routes::set_route(int r, const std::vector<int>& sequence) {
  for (int task : solution_.sequences[r]) {
    if (route_of_[task] != r) continue;  // already claimed by another route
    route_of_[task] = -1;
    position_of_[task] = -1;
  }
  solution_.sequences[r] = sequence;
  refresh(r);
}

void Routes::remove(int task) {
  const int r = route_of_[task];
  if (r < 0) return;
  auto& seq = solution_.sequences[r];
  seq.erase(seq.begin() + position_of_[task]);
  route_of_[task] = -1;
  position_of_[task] = -1;
  refresh(r);
}

void Routes::insert(int task, int r, int k) {
  auto& seq = solution_.sequences[r];
  seq.insert(seq.begin() + k, task);
  refresh(r);
}

Solution Routes::evaluated() const {
  Solution s = solution_;
  evaluate(problem_, s);
  return s;
}

}  // namespace tcf::alloc::memetic
