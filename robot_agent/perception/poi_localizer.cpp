#include "robot_agent/perception/poi_localizer.hpp"

#include "common/perception/camera_model.hpp"
#include "robot_agent/perception/undistortion.hpp"

namespace tcf::perception {

PoiLocalizer::PoiLocalizer(const CameraConfig& camera, const PoiLocalizerParams& params)
    : camera_(camera), params_(params), detector_(params.detector) {
  validate_camera(camera, "PoiLocalizer camera");
}

std::vector<RawObservation> PoiLocalizer::process(const cv::Mat& gray,
                                                  const Eigen::Isometry3d& world_from_camera,
                                                  long step, int robot_id) {
  std::vector<RawObservation> frame;
  const bool undistort = params_.undistort && has_distortion(camera_);
  for (TagDetection d : detector_.detect(gray)) {
    if (d.decision_margin < params_.min_decision_margin) continue;
    if (undistort) d = undistorted(camera_, d);
    LocalizationParams lp = params_.localization;
    if (const auto it = params_.tag_sizes_m.find(d.tag_id); it != params_.tag_sizes_m.end()) {
      lp.tag_size_m = it->second;
    }
    auto obs = localize(camera_, world_from_camera, d, lp);
    if (!obs) continue;
    obs->step = step;
    obs->robot_id = robot_id;
    frame.push_back(*obs);
  }
  add_frame(frame);  // counts the frame
  return frame;
}

void PoiLocalizer::add_frame(const std::vector<RawObservation>& frame) {
  ++frames_;
  observations_.insert(observations_.end(), frame.begin(), frame.end());
  for (const RawObservation& o : frame) by_tag_[o.tag_id].push_back(o);
}

std::vector<RawObservation> PoiLocalizer::process(const cv::Mat& gray, const BodyPose& body,
                                                  long step, int robot_id) {
  return process(gray, camera_pose_in_world(body, camera_), step, robot_id);
}

std::vector<PoiEstimate> PoiLocalizer::estimates() const {
  return group_by_tag_id(observations_, params_.grouping);
}

std::vector<PoiEstimate> PoiLocalizer::estimates(const std::vector<int>& tag_ids) const {
  std::vector<RawObservation> selected;
  for (const int id : tag_ids) {
    const auto it = by_tag_.find(id);
    if (it != by_tag_.end()) selected.insert(selected.end(), it->second.begin(), it->second.end());
  }
  return group_by_tag_id(selected, params_.grouping);
}

std::vector<PoiEstimate> PoiLocalizer::estimates_kmeans(int n, Rng& rng,
                                                        const KMeansParams& params) const {
  std::vector<Eigen::Vector2d> xy;
  xy.reserve(observations_.size());
  for (const auto& o : observations_) xy.emplace_back(o.position_m.x(), o.position_m.y());
  const KMeansResult km = kmeans(xy, n, rng, params);
  std::vector<PoiEstimate> out(km.centers.size());
  std::vector<double> zsum(km.centers.size(), 0.0);
  for (std::size_t i = 0; i < observations_.size(); ++i) {
    zsum[km.labels[i]] += observations_[i].position_m.z();
  }
  for (std::size_t m = 0; m < km.centers.size(); ++m) {
    PoiEstimate& e = out[m];
    e.id = static_cast<int>(m);
    e.observations = km.counts[m];
    e.inlier_weight = km.counts[m];
    const double z = km.counts[m] > 0 ? zsum[m] / km.counts[m] : 0.0;
    e.position_m = Eigen::Vector3d(km.centers[m].x(), km.centers[m].y(), z);
  }
  // Covariance of each cluster mean from its members' spread.
  std::vector<Eigen::Matrix3d> spread(out.size(), Eigen::Matrix3d::Zero());
  for (std::size_t i = 0; i < observations_.size(); ++i) {
    const int m = km.labels[i];
    const Eigen::Vector3d d = observations_[i].position_m - out[m].position_m;
    spread[m] += d * d.transpose();
  }
  for (std::size_t m = 0; m < out.size(); ++m) {
    const double n_m = std::max(1, out[m].observations);
    out[m].covariance_m2 = spread[m] / (n_m * n_m);
  }
  return out;
}

void PoiLocalizer::clear() {
  observations_.clear();
  by_tag_.clear();
  frames_ = 0;
}

}  // namespace tcf::perception
