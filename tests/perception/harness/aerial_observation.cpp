#include "tests/perception/harness/aerial_observation.hpp"

#include <algorithm>
#include <cmath>

#include "common/perception/camera_model.hpp"

namespace tcf::perception {
namespace {

sim::RenderParams render_params(sim::RenderParams render, const SensingModel& sensing) {
  render.exposure_s = sensing.exposure_s;
  render.exposure_gain_sigma = sensing.exposure_gain_sigma;
  if (render.noise_sigma_gray <= 0.0) render.noise_sigma_gray = sensing.image_noise_gray;
  return render;
}

}  // namespace

sim::BodyMotion motion_at(const Trajectory& t, std::size_t i) {
  const std::size_t a = i > 0 ? i - 1 : i, b = i + 1 < t.size() ? i + 1 : i;
  const double dt = t[b].time_s - t[a].time_s;
  if (!(dt > 0.0)) return {};
  const double dyaw = std::remainder(t[b].pose.yaw_rad - t[a].pose.yaw_rad, 2.0 * M_PI);
  return {(t[b].pose.position_m - t[a].pose.position_m) / dt, dyaw / dt};
}

AerialObservationResult run_aerial_observation(const std::vector<ObservedUav>& uavs,
                                               const std::vector<Poi>& pois,
                                               const AerialObservationParams& params) {
  AerialObservationResult result;
  PoiLocalizerParams lp = params.localizer;
  lp.undistort = params.sensing.undistort;
  if (params.sensing.image_noise_gray > 0.0) lp.detector.quad_sigma = 0.8;  // as the agent
  const sim::RenderParams render = render_params(params.render, params.sensing);
  for (const Poi& poi : pois) lp.tag_sizes_m.emplace(poi.tag_id, poi.size_m);
  std::vector<PoiEstimate> all;
  for (const ObservedUav& uav : uavs) {
    CameraConfig camera = uav.camera;
    camera.distortion = params.sensing.lens;
    const sim::CameraRenderer renderer(camera, pois, render);
    PoiLocalizer localizer(camera, lp);
    Rng noise(params.noise_seed + static_cast<std::uint64_t>(uav.robot_id));
    Rng pose_noise(params.pose_noise_seed + static_cast<std::uint64_t>(uav.robot_id));
    PoseErrorProcess pose_error(pose_error_model(params.pose_noise, params.sensing.pose));
    const long period = std::max(1, camera.period_steps);
    for (std::size_t i = 0; i < uav.trajectory.size(); ++i) {
      const TimedPose& sample = uav.trajectory[i];
      if (sample.step % period != 0) continue;
      const Eigen::Isometry3d camera_pose = camera_pose_in_world(sample.pose, camera);
      if (params.skip_empty_frames && !renderer.any_poi_in_view(camera_pose)) {
        ++result.skipped_frames;
        continue;
      }
      const cv::Mat frame = renderer.render(sample.pose, &noise, motion_at(uav.trajectory, i));
      const Eigen::Isometry3d believed =
          camera_pose_in_world(pose_error.believed(sample.pose, sample.time_s, pose_noise), camera);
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
