// exact_allocate(): picks the method for the problem and refuses instances too large for it.
#include "coordinator/allocation/exact.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "common/core/error.hpp"

namespace tcf::alloc {
namespace {

std::string format_count(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", x);
  return text;
}

}  // namespace

ExactPlan plan_exact(const AllocationProblem& problem) {
  const int n = problem.task_count();
  const int m = problem.robot_count();
  ExactPlan plan;
  if (problem.has_prerequisites()) {
    // States: done set x last task per robot (x last robot); an upper bound.
    plan.prerequisite_search = true;
    plan.work = std::pow(2.0, n) * std::pow(n + 1.0, m);
    return plan;
  }
  for (int i = 0; i < m; ++i) {
    int k = 0;
    for (int j = 0; j < n; ++j) k += problem.allowed(i, j) ? 1 : 0;
    plan.work += std::pow(2.0, k) * k * k;  // Held-Karp for robot i
    if (i >= 1 && i <= m - 2) {
      plan.work += std::pow(3.0, k) * std::pow(2.0, n - k);  // assignment DP level i
    }
  }
  return plan;
}

Solution exact_allocate(const AllocationProblem& problem, const ExactLimits& limits) {
  const int n = problem.task_count();
  const int m = problem.robot_count();
  const std::string size = std::to_string(n) + " tasks x " + std::to_string(m) + " robots";
  const ExactPlan plan = plan_exact(problem);
  if (plan.prerequisite_search) {
    if (n > limits.max_prerequisite_tasks) {
      throw InputError("exact: " + size + " with prerequisites is too large (limit " +
                       std::to_string(limits.max_prerequisite_tasks) +
                       " tasks with prerequisites); use --algorithm memetic");
    }
    return detail::exact_by_construction(problem, limits.max_prerequisite_states);
  }
  if (n > limits.max_subset_tasks || plan.work > limits.max_subset_work) {
    throw InputError("exact: " + size + " needs about " + format_count(plan.work) +
                     " steps (limits: " + std::to_string(limits.max_subset_tasks) + " tasks, " +
                     format_count(limits.max_subset_work) + " steps); use --algorithm memetic");
  }
  return detail::exact_by_subsets(problem);
}

}  // namespace tcf::alloc
