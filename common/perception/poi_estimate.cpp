#include "common/perception/poi_estimate.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace tcf::perception {
namespace {

double median(std::vector<double> v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(mid), v.end());
  double m = v[mid];
  if (v.size() % 2 == 0) {
    m = 0.5 * (m + *std::max_element(v.begin(), v.begin() + static_cast<long>(mid)));
  }
  return m;
}

}  // namespace

PoiEstimate robust_average(const std::vector<Eigen::Vector3d>& points,
                           const GroupingParams& params) {
  if (points.empty()) throw std::invalid_argument("robust_average: no points");
  const std::size_t n = points.size();
  Eigen::Vector3d center;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> values(n);
    for (std::size_t i = 0; i < n; ++i) values[i] = points[i][axis];
    center[axis] = median(std::move(values));
  }
  std::vector<double> dist(n), weight(n, 1.0);
  for (int it = 0; it < params.iterations; ++it) {
    for (std::size_t i = 0; i < n; ++i) dist[i] = (points[i] - center).norm();
    const double scale = std::max(params.min_scale_m, 1.4826 * median(dist));
    const double threshold = params.huber_k * scale;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double wsum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      weight[i] = dist[i] <= threshold ? 1.0 : threshold / dist[i];  // Huber
      sum += weight[i] * points[i];
      wsum += weight[i];
    }
    const Eigen::Vector3d next = sum / wsum;
    const double moved = (next - center).norm();
    center = next;
    if (moved < 1e-9) break;
  }
  PoiEstimate e;
  e.position_m = center;
  e.observations = static_cast<int>(n);
  for (double w : weight) e.inlier_weight += w;
  // Spread of the inliers (within 3 robust standard deviations) around the estimate; the
  // covariance of the estimate is that spread over the inlier count.
  for (std::size_t i = 0; i < n; ++i) dist[i] = (points[i] - center).norm();
  const double scale = std::max(params.min_scale_m, 1.4826 * median(dist));
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  int inliers = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (dist[i] > 3.0 * scale) continue;
    const Eigen::Vector3d d = points[i] - center;
    spread += d * d.transpose();
    ++inliers;
  }
  inliers = std::max(inliers, 1);
  spread /= inliers;
  e.covariance_m2 =
      spread / inliers + params.floor_m * params.floor_m * Eigen::Matrix3d::Identity();
  return e;
}

std::vector<PoiEstimate> group_by_tag_id(const std::vector<RawObservation>& observations,
                                         const GroupingParams& params) {
  std::map<int, std::vector<Eigen::Vector3d>> by_tag;
  for (const auto& o : observations) by_tag[o.tag_id].push_back(o.position_m);
  std::vector<PoiEstimate> out;
  for (const auto& [tag, points] : by_tag) {
    if (static_cast<int>(points.size()) < params.min_observations) continue;
    PoiEstimate e = robust_average(points, params);
    e.id = tag;
    e.tag_id = tag;
    out.push_back(e);
  }
  return out;
}

std::vector<PoiEstimate> fuse_estimates(const std::vector<PoiEstimate>& estimates) {
  std::map<int, std::vector<const PoiEstimate*>> by_tag;
  std::vector<PoiEstimate> out;
  for (const auto& e : estimates) {
    if (e.tag_id < 0) {
      out.push_back(e);
    } else {
      by_tag[e.tag_id].push_back(&e);
    }
  }
  for (const auto& [tag, group] : by_tag) {
    double wsum = 0.0;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    PoiEstimate f;
    f.id = tag;
    f.tag_id = tag;
    for (const PoiEstimate* e : group) {
      const double w = std::max(1.0, static_cast<double>(e->observations));
      mean += w * e->position_m;
      wsum += w;
      f.observations += e->observations;
      f.inlier_weight += e->inlier_weight;
    }
    mean /= wsum;
    // Covariance of the weighted mean of independent estimates, plus their disagreement.
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const PoiEstimate* e : group) {
      const double w = std::max(1.0, static_cast<double>(e->observations)) / wsum;
      const Eigen::Vector3d d = e->position_m - mean;
      cov += w * w * e->covariance_m2 + w * d * d.transpose() / static_cast<double>(group.size());
    }
    f.position_m = mean;
    f.covariance_m2 = cov;
    out.push_back(f);
  }
  std::sort(out.begin(), out.end(), [](const PoiEstimate& a, const PoiEstimate& b) {
    return a.tag_id != b.tag_id ? a.tag_id < b.tag_id : a.id < b.id;
  });
  return out;
}

}  // namespace tcf::perception
