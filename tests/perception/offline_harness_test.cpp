// The offline aerial-observation harness: render -> detect -> localise -> filter ->
// evaluate over synthetic flights, asserting the accuracy targets of the issue.
#include <gtest/gtest.h>

#include <cmath>

#include "robot_agent/perception/camera_library.hpp"
#include "tests/perception/harness/offline_run.hpp"
#include "tests/perception/test_cameras.hpp"

namespace tcf::perception {
namespace {

const std::string kRoot = TCF_SOURCE_DIR;

TEST(OfflineHarness, ShortRasterFlightFindsEveryTag) {
  // One UAV with the straight-down camera flies a 4 m raster at 2 m over 4 tags.
  RobotTypeParams params;
  params.max_speed_mps = 0.5;
  params.max_yaw_rate_radps = 2.5;
  params.cruise_height_m = 2.0;
  params.camera = testing::down_camera();
  params.camera->period_steps = 5;
  Task raster;
  raster.type = TaskType::kC;
  raster.location = {1.0, 1.0, 0.0};
  raster.geometry.side_m = 4.0;
  raster.geometry.swath_m = 2.0;
  raster.geometry.height_m = 2.0;
  const std::vector<Poi> pois = {{1, 11, {0.2, 0.3, 0}, 0.4, 0.3},
                                 {2, 12, {2.1, 0.0, 0}, 0.4, 1.3},
                                 {3, 13, {1.5, 2.6, 0}, 0.4, -0.7},
                                 {4, 14, {-0.4, 2.2, 0}, 0.4, 2.9}};
  ObservedUav uav{0, *params.camera,
                  fly_tasks(BodyPose{{-2, -2, 0}, 0, 0, 0}, {raster}, RobotType::kAlpha, params)};
  for (double noise : {0.0, 10.0}) {
    AerialObservationParams op;
    op.render.noise_sigma_gray = noise;
    op.render.blur_sigma_px = noise > 0 ? 0.8 : 0.0;
    const auto r = run_aerial_observation({uav}, pois, op);
    EXPECT_EQ(r.evaluation.found, 4) << noise;
    EXPECT_EQ(r.evaluation.spurious, 0);
    EXPECT_EQ(r.evaluation.tag_id_mismatches, 0);
    EXPECT_LE(r.evaluation.mean_error_m, 0.01);  // target 0.05; measured ~1 mm
    EXPECT_LE(r.evaluation.max_error_m, 0.02);   // target 0.15
    for (const auto& e : r.estimates) EXPECT_GE(e.observations, 2);
  }
}

TEST(OfflineHarness, CameraPoseErrorPropagatesAndAveragesDown) {
  // 5 cm per-axis error on the pose the localiser is given (the renderer uses the truth):
  // each raw estimate inherits it, the grouped estimate averages it over many frames.
  RobotTypeParams params;
  params.cruise_height_m = 2.0;
  params.camera = testing::down_camera();
  Task raster;
  raster.type = TaskType::kC;
  raster.location = {0.0, 0.0, 0.0};
  raster.geometry.side_m = 2.0;
  raster.geometry.swath_m = 1.0;
  raster.geometry.height_m = 2.0;
  const std::vector<Poi> pois = {{1, 21, {0.1, -0.2, 0}, 0.4, 0.0}};
  ObservedUav uav{0, *params.camera,
                  fly_tasks(BodyPose{{-1, -1, 0}, 0, 0, 0}, {raster}, RobotType::kAlpha, params)};
  AerialObservationParams op;
  op.pose_noise.position_m = 0.05;
  const auto r = run_aerial_observation({uav}, pois, op);
  ASSERT_EQ(r.evaluation.found, 1);
  double raw_sq = 0.0;
  for (const auto& o : r.observations) raw_sq += (o.position_m - pois[0].position).squaredNorm();
  const double raw_rms = std::sqrt(raw_sq / r.observations.size());
  EXPECT_GT(raw_rms, 0.04);  // ~0.05 sqrt(2) in xy
  EXPECT_LT(r.evaluation.mean_error_m, raw_rms / 3.0);
}

TEST(OfflineHarness, Rb5ReplicaMeetsTheTarget) {
  // Table A.10 flown with the 45 deg tracking camera and the scenario's (default) sensing
  // model; target mean <= 0.05 m (the thesis's simulation: 0.042 m, real flight 0.099 m).
  for (double noise : {0.0, 8.0}) {
    OfflineRun run;
    run.scenario = kRoot + "/configs/pois/rb5-replica-tasks.yaml";
    run.observation.render.noise_sigma_gray = noise;
    const OfflineRunResult r = run_offline(run);
    EXPECT_EQ(r.scenario.sensing.model, "default");
    EXPECT_EQ(r.observation.evaluation.found, 6) << noise;
    EXPECT_EQ(r.observation.evaluation.spurious, 0);
    EXPECT_LE(r.observation.evaluation.mean_error_m, 0.05);
    EXPECT_GT(r.observation.evaluation.mean_error_m, 0.005);  // the pose error is in
    EXPECT_LE(r.observation.evaluation.max_error_m, 0.15);
  }
}

TEST(OfflineHarness, Scenario16T3RMeetsTheTarget) {
  // The thesis's GrdGenTA sequences (Table 6.2) flown by the three Hectors with their
  // downward cameras, a frame every 5 steps (2 Hz; at 1 Hz Tag 17, at the edge of task
  // 14's view, is seen too rarely), with the default sensing model (pose error, lens, blur,
  // noise). Target: all 30 tags, no spurious,
  // mean <= 0.05 m, none above 0.15 m (thesis: mean 0.241 m, Tag 1 at 1.142 m).
  OfflineRun run;
  run.scenario = kRoot + "/configs/scenarios/16T-3R.yaml";
  run.pois = kRoot + "/configs/pois/16T-3R.yaml";
  run.camera = load_camera(kRoot + "/configs/cameras.yaml", "hector_downward");
  run.sequences = {{6, 7, 8, 3, 2}, {9, 1, 10, 4}, {0, 12, 11, 14, 15, 5, 13}};
  const OfflineRunResult r = run_offline(run);
  const PoiEvaluation& ev = r.observation.evaluation;
  EXPECT_EQ(r.scenario.sensing.model, "default");
  EXPECT_GT(ev.mean_error_m, 0.005);  // ideal: 0.0002 m
  EXPECT_EQ(ev.pois, 30);
  EXPECT_EQ(ev.found, 30);
  EXPECT_EQ(ev.spurious, 0);
  EXPECT_EQ(ev.tag_id_mismatches, 0);
  EXPECT_LE(ev.mean_error_m, 0.05);
  EXPECT_LE(ev.max_error_m, 0.15);
  EXPECT_EQ(r.trajectories.size(), 3u);
}

TEST(OfflineHarness, DeterministicForTheSameSeed) {
  OfflineRun run;
  run.scenario = kRoot + "/configs/pois/rb5-replica-tasks.yaml";
  run.sequences = {{0, 1, 2}};
  run.observation.render.noise_sigma_gray = 12.0;
  const auto a = run_offline(run).observation;
  const auto b = run_offline(run).observation;
  ASSERT_EQ(a.observations.size(), b.observations.size());
  for (std::size_t i = 0; i < a.observations.size(); ++i) {
    EXPECT_EQ(a.observations[i].position_m, b.observations[i].position_m);
  }
  EXPECT_GT(a.observations.size(), 10u);
}

}  // namespace
}  // namespace tcf::perception
