// obstacles: and map:: polygons stored counter-clockwise, map_server maps with
// their thresholds, negate and the image flip, PGM P5/P2, the errors, the writer's round trip.
#include <gtest/gtest.h>

#include <fstream>

#include "common/scenario/occupancy_map.hpp"
#include "common/scenario/pgm_image.hpp"
#include "common/scenario/scenario_io.hpp"
#include "tests/scenario/input_error.hpp"

namespace tcf {
namespace {

namespace fs = std::filesystem;
using scenario_test::kOrigin;
using scenario_test::message_of;
const std::string kHead = "name: x\nrobots: [{id: 0, type: beta, start: [0, 0]}]\ntasks: []\n";

/// A folder of its own under the temp dir, holding the given files.
fs::path folder_with(const std::string& name,
                     const std::vector<std::pair<std::string, std::string>>& files) {
  const fs::path dir = fs::temp_directory_path() / ("tcf_env_test_" + name);
  fs::create_directories(dir);
  for (const auto& [file, text] : files) std::ofstream(dir / file, std::ios::binary) << text;
  return dir;
}

const std::string kMapYaml =
    "image: m.pgm\nresolution: 0.5\norigin: [-1, 2, 0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
// 3 x 2 pixels, top row: black (occupied), white, grey 128 (p = 0.498: unknown); bottom
// row: white, white, black.
const std::string kPgm =
    std::string("P5\n# a comment\n3 2\n255\n") + std::string("\x00\xff\x80\xff\xff\x00", 6);

TEST(ScenarioEnvironment, obstacles_are_stored_counter_clockwise_with_their_keys) {
  const Scenario s = parse_scenario(kHead +
                                        "obstacles:\n"
                                        "  - {vertices: [[0, 0], [0, 1], [1, 1], [1, 0]]}\n"
                                        "  - {vertices: [[2, 0], [3, 0], [3, 1]], height_m: 4, "
                                        "blocks: aerial}\n",
                                    kOrigin);
  ASSERT_EQ(s.environment.obstacles.size(), 2u);
  const Obstacle& square = s.environment.obstacles[0];
  EXPECT_EQ(square.vertices.front(), Eigen::Vector2d(1, 0));  // the clockwise input reversed
  EXPECT_EQ(square.blocks, Blocks::kAll);
  EXPECT_FALSE(square.height_m);
  EXPECT_EQ(square.line, 5);
  EXPECT_EQ(s.environment.obstacles[1].height_m, 4.0);
  EXPECT_EQ(s.environment.obstacles[1].blocks, Blocks::kAerial);
  EXPECT_FALSE(s.environment.empty());
  EXPECT_TRUE(parse_scenario(kHead, kOrigin).environment.empty());
}

TEST(ScenarioEnvironment, bad_polygons_name_the_line_and_the_reason) {
  const auto read = [&](const std::string& obstacle) {
    return message_of([&] { parse_scenario(kHead + "obstacles:\n  - " + obstacle, kOrigin); });
  };
  EXPECT_EQ(read("{vertices: [[0, 0], [1, 0]]}"),
            kOrigin.string() +
                ":5: obstacles[0].vertices: not a simple polygon: fewer than 3 "
                "vertices (2)");
  EXPECT_EQ(read("{vertices: [[0, 0], [1, 1], [1, 0], [0, 1]]}"),
            kOrigin.string() +
                ":5: obstacles[0].vertices: not a simple polygon: edges 0 and 2 "
                "cross");
  EXPECT_EQ(read("{vertices: [[0, 0], [1, 1], [2, 2]]}"),
            kOrigin.string() + ":5: obstacles[0].vertices: not a simple polygon: zero area");
  EXPECT_EQ(read("{vertices: [[0, 0], [1, 0], [0, 0], [0, 1]]}"),
            kOrigin.string() +
                ":5: obstacles[0].vertices: not a simple polygon: vertices 0 "
                "and 2 are the same point");
  EXPECT_EQ(read("{vertices: [[0, 0], [1, 0], [0, 1]], blocks: water}"),
            kOrigin.string() +
                ":5: obstacles[0].blocks: unknown value 'water' (all, aerial or "
                "ground)");
  EXPECT_EQ(read("{vertices: [[0, 0], [1, 0], [0, 1]], height_m: 0}"),
            kOrigin.string() + ":5: obstacles[0].height_m: must be > 0");
}

TEST(ScenarioEnvironment, map_server_map_is_flipped_and_thresholded) {
  const fs::path dir = folder_with("flip", {{"m.yaml", kMapYaml}, {"m.pgm", kPgm}});
  const OccupancyGrid grid = load_occupancy_map(dir / "m.yaml");
  EXPECT_EQ(grid.width_cells, 3);
  EXPECT_EQ(grid.height_cells, 2);
  EXPECT_EQ(grid.resolution_m, 0.5);
  EXPECT_EQ(grid.origin_m, Eigen::Vector2d(-1, 2));
  // Row 0 is the image's bottom row.
  EXPECT_EQ(grid.occupied, (std::vector<std::uint8_t>{0, 0, 1, 1, 0, 1}));
  const fs::path negated = folder_with(
      "negate",
      {{"m.yaml", kMapYaml.substr(0, kMapYaml.find("negate")) + "negate: 1\n"}, {"m.pgm", kPgm}});
  EXPECT_EQ(load_occupancy_map(negated / "m.yaml").occupied,
            (std::vector<std::uint8_t>{1, 1, 0, 0, 1, 1}));
}

TEST(ScenarioEnvironment, pgm_ascii_and_16_bit_read_the_same_values) {
  const GreyImage ascii = parse_pgm("P2\n2 2\n# c\n15\n0 15\n7 3\n");
  EXPECT_EQ(ascii.max_value, 15);
  EXPECT_EQ(ascii.pixels, (std::vector<std::uint16_t>{0, 15, 7, 3}));
  const GreyImage wide = parse_pgm(std::string("P5 2 1 65535\n\x01\x02\xff\xff", 17));
  EXPECT_EQ(wide.pixels, (std::vector<std::uint16_t>{258, 65535}));
}

TEST(ScenarioEnvironment, bad_pgm_inputs_say_why) {
  const auto why = [](const std::string& bytes) { return message_of([&] { parse_pgm(bytes); }); };
  EXPECT_EQ(why("\x89PNG\r\n"), "a PNG image: only PGM (P5, P2) is read, convert it to PGM");
  EXPECT_EQ(why("P6 1 1 255\n"),
            "not a PGM image (expected magic 'P5' or 'P2'; PNG and other formats are not "
            "supported, convert it to PGM)");
  EXPECT_EQ(why("P5 2 2 255\n\x01"), "truncated pixel data (expected 4 bytes, got 1)");
  EXPECT_EQ(why("P5 x"), "PGM header: width: expected a number, got 'x'");
  EXPECT_EQ(why("P2 1 1 9\n10"), "pixel 0 above 9");
  EXPECT_EQ(why("P5 100000 100000 255\n"),
            "100000 x 100000 pixels, more than the 67108864 an image may have");
  EXPECT_EQ(why("P5 1 1 0\n"), "PGM header: maxval 0 below 1");
}

TEST(ScenarioEnvironment, map_errors_name_the_map_file_and_key) {
  const fs::path dir =
      folder_with("errors", {{"m.pgm", kPgm},
                             {"rot.yaml", "image: m.pgm\nresolution: 0.5\norigin: [0, 0, 0.3]\n"},
                             {"png.yaml", "image: m.png\nresolution: 0.5\norigin: [0, 0, 0]\n"},
                             {"m.png", "\x89PNG\r\n\x1a\n"}});
  EXPECT_EQ(
      message_of([&] { load_occupancy_map(dir / "rot.yaml"); }),
      (dir / "rot.yaml").string() + ":3: origin[2]: a rotated map (yaw != 0) is not supported");
  EXPECT_EQ(message_of([&] { load_occupancy_map(dir / "png.yaml"); }),
            (dir / "png.yaml").string() +
                ":1: image: m.png: a PNG image: only PGM (P5, P2) is read, convert it to PGM");
  const fs::path scenario = dir / "s.yaml";
  EXPECT_EQ(message_of([&] { parse_scenario(kHead + "map: nothing.yaml\n", scenario); }),
            scenario.string() + ":4: map: cannot read 'nothing.yaml': no such file");
  EXPECT_EQ(message_of([&] {
              parse_scenario(kHead + "map: {file: rot.yaml, blocks: aerial}\n", scenario);
            }),
            scenario.string() + ":4: map.blocks: a map blocks ground or all");
}

TEST(ScenarioEnvironment, the_writer_round_trips_obstacles_and_map) {
  const fs::path dir = folder_with("round", {{"m.yaml", kMapYaml}, {"m.pgm", kPgm}});
  const Scenario s = parse_scenario(kHead +
                                        "obstacles:\n"
                                        "  - {vertices: [[0.1, 0], [1, 0.3], [0, 1]], "
                                        "height_m: 2.5, blocks: ground}\n"
                                        "map: {file: m.yaml, blocks: all}\n",
                                    dir / "s.yaml");
  ASSERT_TRUE(s.environment.map);
  EXPECT_EQ(s.environment.map->blocks, Blocks::kAll);
  const Scenario again = parse_scenario(to_yaml(s), kOrigin);  // another folder: absolute path
  EXPECT_EQ(again.environment, s.environment) << to_yaml(s);
}

}  // namespace
}  // namespace tcf
