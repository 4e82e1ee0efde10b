// The memetic main loop; reads like HGS-CVRP's Genetic::run(): initial population, then
// per generation selection, crossover, education (local search), insertion, restart.
#include "coordinator/allocation/memetic.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>

#include "common/core/clock.hpp"
#include "common/core/error.hpp"
#include "coordinator/allocation/greedy.hpp"
#include "coordinator/allocation/memetic_crossover.hpp"
#include "coordinator/allocation/memetic_insert.hpp"
#include "coordinator/allocation/memetic_local_search.hpp"
#include "coordinator/allocation/memetic_population.hpp"
#include "coordinator/allocation/memetic_split.hpp"

namespace tcf::alloc {
namespace {

using Clock = std::chrono::steady_clock;

class Memetic {
 public:
  Memetic(const AllocationProblem& problem, const MemeticParams& params, Rng& rng,
          const ProgressCallback& progress, Clock::time_point started, Solution greedy)
      : problem_(problem),
        params_(params),
        rng_(rng),
        progress_(progress),
        started_(started),
        search_(problem, params),
        splitter_(problem),
        inserter_(problem),
        population_(problem.task_count(), params),
        work_(problem),
        greedy_(std::move(greedy)) {
    const int m = problem.robot_count();
    // Robots are interchangeable for Split when each may take the same tasks.
    for (int i = 1; i < m && interchangeable_; ++i) {
      for (int j = 0; j < problem.task_count() && interchangeable_; ++j) {
        interchangeable_ = problem.allowed(i, j) == problem.allowed(0, j);
      }
    }
    all_tasks_.resize(problem.task_count());
    std::iota(all_tasks_.begin(), all_tasks_.end(), 0);
  }

  MemeticResult run() {
    // The greedy allocation (Algorithm 1) first: admissible at once, then educated.
    best_ = std::move(greedy_);
    work_.assign(best_.sequences);
    educate_and_add();
    const long initial =
        params_.initial_population > 0 ? params_.initial_population : 4L * params_.population_size;
    long since_best = 0;
    while (keep_going()) {
      if (population_.size() < 2 || made_ < initial - 1 || since_best >= params_.restart_after) {
        if (since_best >= params_.restart_after) {
          population_.clear();
          since_best = 0;
        }
        if (problem_.task_count() <= params_.random_start_max_tasks) {
          random_individual();
        } else {
          perturbed_best();
        }
      } else {
        crossover();
      }
      ++made_;
      since_best = educate_and_add() ? 0 : since_best + 1;
    }
    return {best_, made_, search_.moves_applied()};
  }

 private:
  bool keep_going() const {
    if (made_ >= params_.iterations) return false;
    return params_.time_limit_s <= 0.0 || elapsed_s() < params_.time_limit_s;
  }
  double elapsed_s() const { return seconds_since(started_); }
  void report() {
    if (progress_) progress_(elapsed_s(), best_.eval.objective, best_.eval.allocated);
  }

  // Local search on work_, then into the population; true if it is a new best.
  bool educate_and_add() {
    memetic::LocalSearch::Hooks hooks;
    if (params_.time_limit_s > 0.0) {
      hooks.deadline = started_ + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(params_.time_limit_s));
    }
    hooks.checkpoint = [this](const memetic::Routes& routes) {
      Solution snapshot = routes.evaluated();  // the search never makes it worse
      if (!better(snapshot, best_)) return;
      best_ = std::move(snapshot);
      report();
    };
    search_.run(work_, rng_, hooks);
    Solution child = work_.evaluated();
    population_.add(child);
    if (!better(child, best_)) return false;
    best_ = std::move(child);
    report();
    return true;
  }

  void random_individual() {
    std::vector<int> tour = all_tasks_;
    for (int k = static_cast<int>(tour.size()) - 1; k > 0; --k) {
      std::swap(tour[k], tour[uniform_int(rng_, 0, k)]);
    }
    from_tour(tour);
  }

  // Ruin and recreate of the best: a random task and its nearest tasks are taken out (with
  // their dependants) and put back by cheapest insertion. On large instances this starts the
  // local search near a good solution instead of from a random one.
  void perturbed_best() {
    work_.assign(best_.sequences);
    const int n = problem_.task_count();
    const int centre = uniform_int(rng_, 0, n - 1);
    const int count = std::max(5, n / 10);
    std::vector<int> nearest = all_tasks_;
    std::nth_element(nearest.begin(), nearest.begin() + std::min(count, n - 1), nearest.end(),
                     [&](int a, int b) {
                       const double da = problem_.task_distance(centre, a);
                       const double db = problem_.task_distance(centre, b);
                       return da != db ? da < db : a < b;
                     });
    for (int k = 0; k < std::min(count, n); ++k) {
      memetic::drop_with_dependants(problem_, work_, nearest[k]);
    }
    std::vector<int> order = all_tasks_;
    for (int k = n - 1; k > 0; --k) std::swap(order[k], order[uniform_int(rng_, 0, k)]);
    inserter_.insert_all(work_, memetic::topological_order(problem_, order));
  }

  void from_tour(std::vector<int> tour) {
    if (problem_.has_prerequisites()) tour = memetic::topological_order(problem_, tour);
    splitter_.split(tour, work_);
    inserter_.insert_all(work_, memetic::topological_order(problem_, tour));
  }

  void crossover() {
    const memetic::Individual& a = population_.select(rng_);
    const memetic::Individual& b = population_.select(rng_);
    if (interchangeable_ || uniform01(rng_) < 0.5) {
      from_tour(memetic::order_crossover(memetic::giant_tour(a.solution),
                                         memetic::giant_tour(b.solution), problem_.task_count(),
                                         rng_));
      return;
    }
    work_.assign(memetic::route_crossover(a.solution, b.solution, problem_.task_count(), rng_));
    if (problem_.has_prerequisites()) memetic::repair_prerequisites(problem_, work_);
    inserter_.insert_all(work_, memetic::topological_order(problem_, all_tasks_));
  }

  const AllocationProblem& problem_;
  MemeticParams params_;
  Rng& rng_;
  ProgressCallback progress_;
  Clock::time_point started_;
  memetic::LocalSearch search_;
  memetic::Splitter splitter_;
  memetic::Inserter inserter_;
  memetic::Population population_;
  memetic::Routes work_;
  Solution greedy_;
  bool interchangeable_ = true;
  std::vector<int> all_tasks_;
  Solution best_;
  long made_ = 0;
};

}  // namespace

MemeticResult memetic_allocate(const AllocationProblem& problem, const MemeticParams& params,
                               Rng& rng, const ProgressCallback& progress) {
  if (const auto error = validate(params)) throw InputError("memetic: " + *error);
  // The greedy allocation (Algorithm 1) first, reported before the search's set-up (neighbour
  // lists, leg table) so that a feasible answer is out at once even on large instances.
  const Clock::time_point started = Clock::now();
  Solution greedy = greedy_allocate(problem);
  if (progress) {
    progress(seconds_since(started), greedy.eval.objective, greedy.eval.allocated);
  }
  return Memetic(problem, params, rng, progress, started, std::move(greedy)).run();
}

}  // namespace tcf::alloc
