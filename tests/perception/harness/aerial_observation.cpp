#include "tests/perception/harness/aerial_observation.hpp"

#include <algorithm>

#include "common/perception/camera_model.hpp"

namespace tcf::perception {

AerialObservationResult run_aerial_observation(const std::vector<ObservedUav>& uavs,
                                               const std::vector<Poi>& pois,
                                               const AerialObservationParams& params) {
  AerialObservationResult result;
  PoiLocalizerParams lp = params.localizer;
  for (const Poi& poi : pois) lp.tag_sizes_m.emplace(poi.tag_id, poi.size_m);
  std::vector<PoiEstimate> all;
  for (const ObservedUav& uav : uavs) {
    const sim::CameraRenderer renderer(uav.camera, pois, params.render);
    PoiLocalizer localizer(uav.camera, lp);
    Rng noise(params.noise_seed + static_cast<std::uint64_t>(uav.robot_id));
    Rng pose_noise(params.pose_noise_seed + static_cast<std::uint64_t>(uav.robot_id));
    const long period = std::max(1, uav.camera.period_steps);
    for (const TimedPose& sample : uav.trajectory) {
      if (sample.step % period != 0) continue;
      const Eigen::Isometry3d camera_pose = camera_pose_in_world(sample.pose, uav.camera);
      if (params.skip_empty_frames && !renderer.any_poi_in_view(camera_pose)) {
        ++result.skipped_frames;
        continue;
      }
      const cv::Mat frame = renderer.render(camera_pose, &noise);
      const Eigen::Isometry3d believed =
          camera_pose_in_world(perturbed(sample.pose, params.pose_noise, pose_noise), uav.camera);
      localizer.process(frame, believed, sample.step, uav.robot_id);
      ++result.frames;
    }
    result.per_uav.push_back(localizer.estimates());
    all.insert(all.end(), result.per_uav.back().begin(), result.per_uav.back().end());
    result.observations.insert(result.observations.end(), localizer.observations().begin(),
                               localizer.observations().end());
  }
  result.estimates = fuse_estimates(all);
  result.evaluation = evaluate(result.estimates, pois, params.evaluation);
  // The thesis's filter over everything all UAVs saw (eq. 4.46).
  std::vector<Eigen::Vector2d> xy;
  for (const auto& o : result.observations) xy.emplace_back(o.position_m.x(), o.position_m.y());
  Rng km_rng(params.kmeans_seed);
  const KMeansResult km = kmeans(xy, static_cast<int>(pois.size()), km_rng);
  for (std::size_t m = 0; m < km.centers.size(); ++m) {
    PoiEstimate e;
    e.id = static_cast<int>(m);
    e.position_m = Eigen::Vector3d(km.centers[m].x(), km.centers[m].y(), 0.0);
    e.observations = km.counts[m];
    result.kmeans_estimates.push_back(e);
  }
  result.kmeans_evaluation = evaluate(result.kmeans_estimates, pois, params.evaluation);
  return result;
}

}  // namespace tcf::perception
