#include "common/perception/matching.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace tcf::perception {

std::vector<int> hungarian(const Eigen::MatrixXd& cost) {
  const int rows = static_cast<int>(cost.rows());
  const int cols = static_cast<int>(cost.cols());
  if (!cost.allFinite()) throw std::invalid_argument("hungarian: cost must be finite");
  if (rows == 0 || cols == 0) return std::vector<int>(rows, -1);
  // Shortest augmenting paths with potentials (Kuhn-Munkres, Jonker-Volgenant style) on
  // an n x m matrix with n <= m; transpose otherwise.
  const bool transposed = rows > cols;
  const Eigen::MatrixXd a = transposed ? Eigen::MatrixXd(cost.transpose()) : cost;
  const int n = static_cast<int>(a.rows());
  const int m = static_cast<int>(a.cols());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0), minv(m + 1);
  std::vector<int> owner(m + 1, 0), way(m + 1, 0);  // owner[j]: row (1-based) holding column j
  std::vector<char> used(m + 1);
  for (int i = 1; i <= n; ++i) {
    owner[0] = i;
    int j0 = 0;
    std::fill(minv.begin(), minv.end(), inf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[j0] = 1;
      const int i0 = owner[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double reduced = a(i0 - 1, j - 1) - u[i0] - v[j];
        if (reduced < minv[j]) {
          minv[j] = reduced;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[owner[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (owner[j0] != 0);
    do {  // augment along the path
      const int j1 = way[j0];
      owner[j0] = owner[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> result(rows, -1);
  for (int j = 1; j <= m; ++j) {
    if (owner[j] == 0) continue;
    if (transposed) {
      result[j - 1] = owner[j] - 1;
    } else {
      result[owner[j] - 1] = j - 1;
    }
  }
  return result;
}

std::vector<geometry::Polygon> roof_footprints(const Environment& environment) {
  std::vector<geometry::Polygon> roofs;
  for (const Obstacle& obstacle : environment.obstacles) {
    if (stands_above_ground(obstacle)) roofs.push_back(obstacle.vertices);
  }
  return roofs;
}

PoiEvaluation evaluate(const std::vector<PoiEstimate>& estimates, const std::vector<Poi>& all_truth,
                       const EvaluationParams& params) {
  if (!(params.gate_m > 0.0)) throw std::invalid_argument("evaluate: gate_m must be > 0");
  PoiEvaluation ev;
  std::vector<Poi> ground_truth;  // the visible ones: under no roof
  for (const Poi& poi : all_truth) {
    const Eigen::Vector2d at = poi.position.head<2>();
    const bool hidden = std::any_of(params.roofs.begin(), params.roofs.end(),
                                    [&](const auto& roof) { return geometry::contains(roof, at); });
    if (hidden) {
      ev.not_visible_ids.push_back(poi.id);
    } else {
      ground_truth.push_back(poi);
    }
  }
  ev.not_visible = static_cast<int>(ev.not_visible_ids.size());
  ev.pois = static_cast<int>(ground_truth.size());
  ev.estimates = static_cast<int>(estimates.size());
  auto distance = [&](const Poi& p, const PoiEstimate& e) {
    Eigen::Vector3d d = e.position_m - p.position;
    if (params.planar) d.z() = 0.0;
    return d.norm();
  };
  Eigen::MatrixXd cost(ev.pois, ev.estimates);
  for (int i = 0; i < ev.pois; ++i) {
    for (int j = 0; j < ev.estimates; ++j) cost(i, j) = distance(ground_truth[i], estimates[j]);
  }
  const std::vector<int> assignment = hungarian(cost);
  std::vector<double> errors;
  for (int i = 0; i < ev.pois; ++i) {
    PoiMatch m;
    m.poi_id = ground_truth[i].id;
    m.poi_tag_id = ground_truth[i].tag_id;
    const int j = assignment[i];
    if (j >= 0) {
      m.estimate_index = j;
      m.estimate_tag_id = estimates[j].tag_id;
      m.error_m = cost(i, j);
      m.found = m.error_m <= params.gate_m;
    }
    if (m.found) {
      ++ev.found;
      errors.push_back(m.error_m);
      if (m.estimate_tag_id >= 0 && m.estimate_tag_id != m.poi_tag_id) ++ev.tag_id_mismatches;
    }
    ev.matches.push_back(m);
  }
  ev.missed = ev.pois - ev.found;
  ev.pois = static_cast<int>(all_truth.size());
  ev.spurious = ev.estimates - ev.found;
  if (!errors.empty()) {
    double sum = 0.0;
    for (double e : errors) sum += e;
    ev.mean_error_m = sum / static_cast<double>(errors.size());
    ev.max_error_m = *std::max_element(errors.begin(), errors.end());
    std::sort(errors.begin(), errors.end());
    const std::size_t mid = errors.size() / 2;
    ev.median_error_m = errors.size() % 2 ? errors[mid] : 0.5 * (errors[mid - 1] + errors[mid]);
  }
  std::stable_sort(ev.matches.begin(), ev.matches.end(), [](const PoiMatch& a, const PoiMatch& b) {
    if (a.found != b.found) return !a.found;  // missed first, then decreasing error
    return a.error_m > b.error_m;
  });
  return ev;
}

}  // namespace tcf::perception
