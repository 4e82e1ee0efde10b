// Mission-report `pois` (JSON) and ground-truth POI files (YAML): the shipped files load
// with the thesis's values; bad input names the file, key or line.
#include "common/perception/poi_report.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "common/core/error.hpp"
#include "common/scenario/scenario_io.hpp"
#include "robot_agent/perception/camera_library.hpp"

namespace tcf::perception {
namespace {

const std::string kRoot = TCF_SOURCE_DIR;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GroundTruth, Table64PoisLoad) {
  const auto pois = load_ground_truth_pois(kRoot + "/configs/pois/16T-3R.yaml");
  ASSERT_EQ(pois.size(), 30u);
  EXPECT_EQ(pois[0].id, 1);
  EXPECT_DOUBLE_EQ(pois[0].position.x(), 5.150);  // Tag 1 of Table 6.4
  EXPECT_DOUBLE_EQ(pois[0].position.y(), 8.107);
  EXPECT_DOUBLE_EQ(pois[29].position.x(), -4.527);  // Tag 30
  EXPECT_DOUBLE_EQ(pois[29].position.y(), -5.099);
}

TEST(GroundTruth, Table65PoisAndTheReplicaScenarioAgree) {
  const auto pois = load_ground_truth_pois(kRoot + "/configs/pois/rb5-replica.yaml");
  ASSERT_EQ(pois.size(), 6u);
  EXPECT_DOUBLE_EQ(pois[4].position.x(), 4.10);  // Tag 5 (4.10, -0.64)
  EXPECT_DOUBLE_EQ(pois[4].position.y(), -0.64);
  const Scenario s = load_scenario(kRoot + "/configs/pois/rb5-replica-tasks.yaml");
  ASSERT_EQ(s.tasks.size(), 18u);  // Table A.10
  EXPECT_EQ(s.tasks[7].type, TaskType::kB);
  EXPECT_DOUBLE_EQ(*s.tasks[7].geometry.heading_rad, -2.40);  // order 8
  EXPECT_DOUBLE_EQ(s.tasks[9].location.y(), -0.69);           // order 10
  ASSERT_EQ(s.pois.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_TRUE(s.pois[i].position.isApprox(pois[i].position));
  ASSERT_TRUE(s.params(RobotType::kAlpha).camera);
  EXPECT_NEAR(s.params(RobotType::kAlpha).camera->body_to_link[4], 0.7853981633974483, 1e-15);
}

TEST(GroundTruth, BadFilesNameLineAndKey) {
  EXPECT_EQ(error_of([] { parse_ground_truth_pois("name: x\n", "f.yaml"); }),
            "f.yaml: missing key 'pois'");
  EXPECT_EQ(error_of([] {
              parse_ground_truth_pois("pois:\n  - {id: 1, tag_id: 2, position: [1, x]}\n",
                                      "f.yaml");
            }),
            "f.yaml:2: pois[0].position: must be a number");
  EXPECT_EQ(error_of([] {
              parse_ground_truth_pois(
                  "pois:\n  - {id: 1, tag_id: 2, position: [1, 2]}\n"
                  "  - {id: 1, tag_id: 3, position: [1, 2]}\n",
                  "f.yaml");
            }),
            "f.yaml:3: pois[1].id: duplicate id 1");
  EXPECT_EQ(error_of([] {
              parse_ground_truth_pois("pois:\n  - {id: 1, tag_id: 2, position: [1, 2], s: 1}\n",
                                      "f.yaml");
            }),
            "f.yaml:2: pois[0].s: unknown key");
}

TEST(Report, ParsesAndRoundTrips) {
  const std::string text = R"({"scenario": "x", "scenario_file": "s.yaml", "pois": [
      {"id": 3, "tag_id": 7, "position": [1.5, -2, 0], "observations": 12}]})";
  const PoiReport r = parse_poi_report(text, "r.json", "/data");
  EXPECT_EQ(r.scenario_file, "/data/s.yaml");
  ASSERT_EQ(r.pois.size(), 1u);
  EXPECT_EQ(r.pois[0].tag_id, 7);
  EXPECT_EQ(r.pois[0].observations, 12);
  EXPECT_TRUE(r.pois[0].position_m.isApprox(Eigen::Vector3d(1.5, -2, 0)));
  const nlohmann::json back = {{"pois", estimates_to_json(r.pois)}};
  const PoiReport again = parse_poi_report(back.dump(), "back");
  EXPECT_TRUE(again.pois[0].position_m.isApprox(r.pois[0].position_m));
}

TEST(Report, BadReportsNameTheKey) {
  EXPECT_EQ(error_of([] { parse_poi_report("{}", "r.json"); }), "r.json: missing key 'pois'");
  EXPECT_EQ(error_of([] { parse_poi_report(R"({"pois": [{"id": 1}]})", "r.json"); }),
            "r.json: pois[0]: missing key 'position'");
  EXPECT_EQ(error_of([] {
              parse_poi_report(R"({"pois": [{"id": 1, "position": [1, "a"]}]})", "r.json");
            }),
            "r.json: pois[0].position[1]: must be a number");
  EXPECT_EQ(error_of([] {
              parse_poi_report(
                  R"({"pois": [{"id": 1, "position": [1, 2]}, {"id": 1, "position": [1, 2]}]})",
                  "r.json");
            }),
            "r.json: pois[1].id: duplicate id 1");
}

TEST(CameraLibrary, ShippedCamerasLoad) {
  const auto cams = load_camera_library(kRoot + "/configs/cameras.yaml");
  ASSERT_EQ(cams.size(), 3u);
  const CameraConfig& rb5 = cams.at("rb5_tracking");
  EXPECT_DOUBLE_EQ(rb5.body_to_link[0], 0.087);  // eq. A.24
  EXPECT_DOUBLE_EQ(rb5.body_to_link[2], -0.001);
  EXPECT_NEAR(rb5.body_to_link[4], 0.7853981633974483, 1e-15);
  EXPECT_NEAR(rb5.link_to_image[3], -1.5707963267948966, 1e-15);  // eq. A.25
  EXPECT_NEAR(cams.at("hector_downward").body_to_link[4], 1.5707963267948966, 1e-15);
  EXPECT_EQ(error_of([] { load_camera(kRoot + "/configs/cameras.yaml", "nope"); }),
            kRoot +
                "/configs/cameras.yaml: no camera 'nope' (have: downward, hector_downward, "
                "rb5_tracking)");
}

// A sequence or mapping used as a key is bad input naming file and line, not a yaml-cpp
// exception (which would end the process with SIGABRT).
TEST(CameraLibrary, NonScalarKeysNameFileAndLine) {
  const std::string path = testing::TempDir() + "tcf_cameras_bad_key.yaml";
  std::ofstream(path) << "{[1, 2]: x}\n";
  EXPECT_EQ(error_of([&] { load_camera_library(path); }),
            path + ":1: camera name: expected a key name");
  std::ofstream(path) << "cam:\n  width_px: 4\n  ? [1, 2]\n  : 3\n";
  EXPECT_EQ(error_of([&] { load_camera_library(path); }), path + ":3: cam: expected a key name");
}

}  // namespace
}  // namespace tcf::perception
