// Aerial observation in the running fleet (thesis 6.1.2, 6.1.3): the sim renders the UAVs'
// camera frames in lockstep, the agents localise the AprilTags, the coordinator fuses the
// estimates into the report. Targets of the aerial observation, with the default sensing model
// (pose error, lens, motion blur, noise): 16T-3R all 30 tags found, none spurious, mean
// error <= 0.05 m, none above 0.15 m; RB5 replica mean <= 0.05 m; deterministic.
#include <gtest/gtest.h>

#include "common/scenario/scenario_io.hpp"
#include "tests/dds_domains.hpp"
#include "tests/integration/harness.hpp"

namespace tcf::test {
namespace {

// The 16T-3R targets with the flags' heavier image noise (sigma 8 gray levels) and
// white pose error (5 cm per axis, 0.02 rad, per frame, instead of the scenario's drifting
// VIO-like bias) on top of the default lens and blur: image noise costs detections, pose
// error moves the estimates (the thesis's Gazebo run: mean 0.241 m). The default model is
// checked by full_mission_test. The scenario carries its 30 POIs (Table 6.4).
TEST(AerialObservation, MultiUav16T3RFindsEveryTagAccuratelyWithImageAndPoseNoise) {
  const std::string out = fresh_dir("aerial_16T-3R_noise");
  ASSERT_EQ(load_scenario(scenario_path("16T-3R")).pois.size(), 30u);
  ASSERT_EQ(run_launcher(scenario_path("16T-3R"), out, domain::kAerial16T3R,
                         {"--algorithm", "grdgenta", "--image-noise-gray", "8", "--pose-noise-m",
                          "0.05", "--pose-noise-rad", "0.02"}),
            0)
      << read_text(out + ".launch.log");
  const nlohmann::json report = read_json(out + "/report.json");
  ASSERT_TRUE(report.contains("poi_evaluation"));
  const nlohmann::json& e = report["poi_evaluation"];
  EXPECT_EQ(e["pois"], 30);
  EXPECT_EQ(e["found"], 30);
  EXPECT_EQ(e["spurious"], 0);
  EXPECT_LE(e["mean_error_m"].get<double>(), 0.05);
  EXPECT_LE(e["max_error_m"].get<double>(), 0.15);
  // The pose error reached the agents: without it the error is sub-millimetre.
  EXPECT_GT(e["mean_error_m"].get<double>(), 0.005);
  EXPECT_EQ(report["pois"].size(), 30u);
}

TEST(AerialObservation, Rb5ReplicaIsAccurateAndDeterministic) {
  const std::string a = fresh_dir("aerial_rb5_a");
  const std::string b = fresh_dir("aerial_rb5_b");
  ASSERT_EQ(run_launcher(scenario_path("rb5-replica"), a, domain::kAerialRb5), 0)
      << read_text(a + ".launch.log");
  ASSERT_EQ(run_launcher(scenario_path("rb5-replica"), b, domain::kAerialRb5), 0)
      << read_text(b + ".launch.log");
  const nlohmann::json report = read_json(a + "/report.json");
  const nlohmann::json& e = report["poi_evaluation"];
  EXPECT_EQ(e["found"], e["pois"]);
  EXPECT_GT(e["pois"].get<int>(), 0);
  EXPECT_EQ(e["spurious"], 0);
  EXPECT_LE(e["mean_error_m"].get<double>(), 0.05);  // thesis, real RB5: 0.099 m
  // The default sensing model ran (a perfect pinhole at the true pose gives ~0.2 mm).
  EXPECT_EQ(report["sensing"]["model"], "default");
  EXPECT_GT(e["mean_error_m"].get<double>(), 0.005);
  // Frames in lockstep: the same flight and the same estimates, bit for bit.
  EXPECT_TRUE(read_text(a + "/trajectory.jsonl") == read_text(b + "/trajectory.jsonl"));
  EXPECT_EQ(report["pois"], read_json(b + "/report.json")["pois"]);
}

}  // namespace
}  // namespace tcf::test
