// The scenario's sensing: block: default on, `ideal` off, overrides, errors that
// name the file, line and key, and the writer's round trip.
#include <gtest/gtest.h>

#include "common/scenario/scenario_io.hpp"
#include "tests/scenario/input_error.hpp"

namespace tcf {
namespace {

namespace fs = std::filesystem;
using scenario_test::kOrigin;
using scenario_test::message_of;
const std::string kHead = "name: x\nrobots: [{id: 0, type: alpha, start: [0, 0]}]\ntasks: []\n";

TEST(ScenarioSensing, absent_is_the_default_model_and_every_uav_camera_gets_its_lens) {
  const Scenario s = parse_scenario(kHead, kOrigin);
  EXPECT_EQ(s.sensing, SensingModel{});
  EXPECT_EQ(s.sensing.model, "default");
  EXPECT_GT(s.sensing.pose.position_bias_m, 0.0);
  ASSERT_TRUE(s.params(RobotType::kAlpha).camera);
  EXPECT_EQ(s.params(RobotType::kAlpha).camera->distortion, s.sensing.lens);
  EXPECT_FALSE(s.params(RobotType::kBeta).camera);  // UGVs have none
}

TEST(ScenarioSensing, ideal_switches_everything_off) {
  const Scenario s = parse_scenario(kHead + "sensing: ideal\n", kOrigin);
  EXPECT_EQ(s.sensing, SensingModel::ideal());
  EXPECT_FALSE(s.sensing.pose.enabled());
  EXPECT_EQ(s.sensing.exposure_s, 0.0);
  const std::array<double, 4> pinhole{};
  EXPECT_EQ(s.params(RobotType::kAlpha).camera->distortion, pinhole);
}

TEST(ScenarioSensing, a_map_changes_values_of_its_base_model) {
  const Scenario s = parse_scenario(
      kHead +
          "sensing:\n  model: ideal\n  pose: {position_bias_m: 0.1, bias_time_s: 5}\n"
          "  lens: [-0.1, 0.01, 0, 0]\n  exposure_s: 0.004\n  undistort: false\n",
      kOrigin);
  EXPECT_EQ(s.sensing.model, "custom");
  EXPECT_EQ(s.sensing.pose.position_bias_m, 0.1);
  EXPECT_EQ(s.sensing.pose.bias_time_s, 5.0);
  EXPECT_EQ(s.sensing.pose.position_white_m, 0.0);  // from ideal
  EXPECT_EQ(s.sensing.exposure_s, 0.004);
  EXPECT_FALSE(s.sensing.undistort);
  EXPECT_EQ(s.params(RobotType::kAlpha).camera->distortion[0], -0.1);
  // The base's own values leave the name alone.
  EXPECT_EQ(parse_scenario(kHead + "sensing: {model: ideal, exposure_s: 0}\n", kOrigin).sensing,
            SensingModel::ideal());
}

TEST(ScenarioSensing, bad_blocks_name_file_line_and_key) {
  const std::string file = kOrigin.string();
  EXPECT_EQ(message_of([&] { parse_scenario(kHead + "sensing: blurry\n", kOrigin); }),
            file + ":4: sensing: unknown sensing model 'blurry' (default or ideal)");
  EXPECT_EQ(message_of([&] { parse_scenario(kHead + "sensing:\n  pose: {drift: 1}\n", kOrigin); }),
            file + ":5: sensing.pose.drift: unknown key");
  EXPECT_NE(message_of([&] {
              parse_scenario(kHead + "sensing: {exposure_s: 2}\n", kOrigin);
            }).find(":4: sensing.exposure_s: "),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              parse_scenario(kHead + "sensing: {lens: [0, 0, 0]}\n", kOrigin);
            }).find("sensing.lens: expected 4 numbers"),
            std::string::npos);
  // k1 = -0.9 folds the hector camera's image back on itself before its corner.
  EXPECT_NE(message_of([&] {
              parse_scenario(kHead + "sensing: {lens: [-0.9, 0, 0, 0]}\n", kOrigin);
            }).find(":4: sensing.lens: the lens folds back"),
            std::string::npos);
}

TEST(ScenarioSensing, the_writer_round_trips_every_model) {
  for (const std::string block :
       {"", "sensing: ideal\n",
        "sensing: {pose: {attitude_bias_rad: 0.02}, image_noise_gray: 7}\n"}) {
    const Scenario s = parse_scenario(kHead + block, kOrigin);
    EXPECT_EQ(parse_scenario(to_yaml(s), kOrigin).sensing, s.sensing) << to_yaml(s);
  }
}

TEST(ScenarioSensing, every_shipped_scenario_runs_the_default_model) {
  for (const auto& entry : fs::directory_iterator(fs::path(TCF_SOURCE_DIR) / "configs/scenarios")) {
    EXPECT_EQ(load_scenario(entry.path()).sensing.model, "default") << entry.path();
  }
}

}  // namespace
}  // namespace tcf
