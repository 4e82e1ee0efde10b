#pragma once
// Offline aerial observation (no DDS): for each UAV, every camera period along its
// trajectory, render the frame its camera sees (sim/camera), detect and localise the tags
// (PoiLocalizer), then filter per UAV and fuse the UAVs' estimates into one map, as the
// fleet will. Lets the accuracy targets be checked before the DDS fleet exists.
#include <cstdint>
#include <vector>

#include "common/perception/matching.hpp"
#include "common/scenario/scenario.hpp"
#include "robot_agent/perception/poi_localizer.hpp"
#include "robot_agent/perception/pose_noise.hpp"
#include "sim/camera/camera_renderer.hpp"
#include "tests/perception/harness/synthetic_flight.hpp"

namespace tcf::perception {

struct ObservedUav {
  int robot_id = 0;       ///< robot id, carried into the observations
  CameraConfig camera;    ///< its camera (intrinsics, extrinsics, period_steps)
  Trajectory trajectory;  ///< one pose per sim step
};

struct AerialObservationParams {
  sim::RenderParams render;        ///< renderer settings (noise, blur, texture)
  PoiLocalizerParams localizer;    ///< detection, range method, grouping
  std::uint64_t noise_seed = 7;    ///< seed of the image noise (one Rng per UAV: seed + id)
  std::uint64_t kmeans_seed = 11;  ///< seed of the thesis k-means filter
  EvaluationParams evaluation;     ///< matching gate and metric
  /// Skip frames in which no part of any marker can appear (they could only add false
  /// detections on bare ground, which tests check separately); saves most transit frames.
  bool skip_empty_frames = true;
  /// The sensing model (common/scenario/sensing.hpp): lens (replaces each UAV camera's distortion),
  /// motion blur over the exposure (velocities from the trajectory), gain, sensor noise unless
  /// render.noise_sigma_gray is set, the pose error of the localiser's camera pose, undistortion.
  SensingModel sensing = SensingModel::ideal();
  /// White Gaussian error per frame of the camera pose the localiser is given instead of
  /// sensing.pose, when set (the agent's --pose-noise-* flags).
  PoseNoise pose_noise;
  std::uint64_t pose_noise_seed = 13;  ///< seed of the pose error (one Rng per UAV: seed + id)
};

struct AerialObservationResult {
  std::vector<PoiEstimate> estimates;             ///< fused map (grouped by tag id)
  std::vector<std::vector<PoiEstimate>> per_uav;  ///< each UAV's own estimates
  std::vector<PoiEstimate> kmeans_estimates;      ///< thesis filter, n = number of POIs
  std::vector<RawObservation> observations;       ///< every raw estimate, all UAVs
  PoiEvaluation evaluation;                       ///< of the fused map against the POIs
  PoiEvaluation kmeans_evaluation;                ///< of the k-means centres against the POIs
  long frames = 0;                                ///< frames rendered and processed
  long skipped_frames = 0;  ///< camera-due frames with no marker in view (not rendered)
};

/// The body's velocity and yaw rate at sample i by central differences of the trajectory
/// (what blurs its frame).
sim::BodyMotion motion_at(const Trajectory& trajectory, std::size_t i);

/// Runs the pipeline. The POIs are the world the renderer draws and the ground truth.
AerialObservationResult run_aerial_observation(const std::vector<ObservedUav>& uavs,
                                               const std::vector<Poi>& pois,
                                               const AerialObservationParams& params = {});

}  // namespace tcf::perception
