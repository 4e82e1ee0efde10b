#include "coordinator/allocation/memetic_population.hpp"

#include <algorithm>
#include <numeric>

namespace tcf::alloc::memetic {

Population::Population(int task_count, const MemeticParams& params)
    : task_count_(task_count), params_(params) {}

double Population::distance(const Individual& a, const Individual& b) const {
  // Broken pairs: tasks whose neighbour in a is not a neighbour in b (either direction, as
  // a route reversed is nearly the same route), or allocated in one and not the other.
  int broken = 0;
  for (int t = 0; t < task_count_; ++t) {
    const int s = a.successor[t];
    if ((s == -2) != (b.successor[t] == -2)) {
      ++broken;
    } else if (s != -2 && s != b.successor[t] && s != b.predecessor[t]) {
      ++broken;
    } else if (s != -2 && a.predecessor[t] == -1 && b.predecessor[t] != -1 &&
               b.successor[t] != -1) {
      ++broken;
    }
  }
  return task_count_ > 0 ? static_cast<double>(broken) / task_count_ : 0.0;
}

void Population::add(const Solution& solution) {
  auto individual = std::make_unique<Individual>();
  individual->solution = solution;
  individual->successor.assign(task_count_, -2);
  individual->predecessor.assign(task_count_, -2);
  for (const auto& seq : solution.sequences) {
    for (std::size_t k = 0; k < seq.size(); ++k) {
      individual->predecessor[seq[k]] = k == 0 ? -1 : seq[k - 1];
      individual->successor[seq[k]] = k + 1 == seq.size() ? -1 : seq[k + 1];
    }
  }
  for (int i = 0; i < size(); ++i) {
    const double d = distance(*members_[i], *individual);
    distances_[i].push_back(d);
  }
  members_.push_back(std::move(individual));
  distances_.emplace_back(distances_.size() + 1, 0.0);
  for (int i = 0; i + 1 < size(); ++i) distances_.back()[i] = distances_[i].back();
  if (size() >= params_.population_size + params_.generation_size) {
    while (size() > params_.population_size) remove_worst();
  }
  update_biased_fitness();
}

void Population::update_biased_fitness() {
  const int n = size();
  if (n == 0) return;
  if (n == 1) {
    members_[0]->biased_fitness = 0.0;
    return;
  }
  std::vector<int> by_cost(n);
  std::iota(by_cost.begin(), by_cost.end(), 0);
  std::stable_sort(by_cost.begin(), by_cost.end(), [&](int a, int b) {
    return better(members_[a]->solution, members_[b]->solution);
  });
  // Diversity contribution: mean distance to the `close` nearest others.
  std::vector<double> contribution(n);
  std::vector<double> d;
  for (int i = 0; i < n; ++i) {
    d.clear();
    for (int j = 0; j < n; ++j) {
      if (j != i) d.push_back(distances_[i][j]);
    }
    const int k = std::min(params_.close, n - 1);
    std::partial_sort(d.begin(), d.begin() + k, d.end());
    contribution[i] = std::accumulate(d.begin(), d.begin() + k, 0.0) / k;
  }
  std::vector<int> by_diversity(n);
  std::iota(by_diversity.begin(), by_diversity.end(), 0);
  std::stable_sort(by_diversity.begin(), by_diversity.end(),
                   [&](int a, int b) { return contribution[a] > contribution[b]; });
  std::vector<double> fit_rank(n), div_rank(n);
  for (int r = 0; r < n; ++r) {
    fit_rank[by_cost[r]] = static_cast<double>(r) / (n - 1);
    div_rank[by_diversity[r]] = static_cast<double>(r) / (n - 1);
  }
  const double weight = 1.0 - static_cast<double>(std::min(params_.elite, n)) / n;
  for (int i = 0; i < n; ++i) members_[i]->biased_fitness = fit_rank[i] + weight * div_rank[i];
}

void Population::remove_worst() {
  const int n = size();
  if (n == 0) return;
  update_biased_fitness();
  int worst = -1;
  bool worst_clone = false;
  for (int i = 0; i < n; ++i) {
    bool clone = false;
    for (int j = 0; j < n && !clone; ++j) {
      clone = j != i && distances_[i][j] == 0.0;
    }
    if (worst < 0 || (clone && !worst_clone) ||
        (clone == worst_clone && members_[i]->biased_fitness > members_[worst]->biased_fitness)) {
      worst = i;
      worst_clone = clone;
    }
  }
  members_.erase(members_.begin() + worst);
  distances_.erase(distances_.begin() + worst);
  for (auto& row : distances_) row.erase(row.begin() + worst);
}

const Individual& Population::select(Rng& rng) const {
  const Individual& a = *members_[uniform_int(rng, 0, size() - 1)];
  const Individual& b = *members_[uniform_int(rng, 0, size() - 1)];
  return a.biased_fitness <= b.biased_fitness ? a : b;
}

}  // namespace tcf::alloc::memetic
