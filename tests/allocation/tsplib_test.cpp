// TSPLIB reader, the thesis's eil51 encoding (Section 3.3.1) and its GrdTA value (Table 3.3).
#include "coordinator/allocation/tsplib.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/core/error.hpp"
#include "common/scenario/scenario_io.hpp"
#include "coordinator/allocation/greedy.hpp"

namespace tcf::alloc {
namespace {

const std::string kEil51 = std::string(TCF_ALLOCATION_DATA_DIR) + "/eil51.tsp";

TEST(allocation, tsplib_reads_eil51) {
  const TsplibInstance eil51 = read_tsplib(kEil51);
  EXPECT_EQ(eil51.name, "eil51");
  ASSERT_EQ(eil51.cities.size(), 51u);
  EXPECT_EQ(eil51.cities[0], Eigen::Vector2d(37, 52));   // node 1
  EXPECT_EQ(eil51.cities[50], Eigen::Vector2d(30, 40));  // node 51
}

TEST(allocation, tsplib_thesis_encoding_has_return_tasks) {
  const Scenario s = tsplib_scenario(read_tsplib(kEil51), 5, TsplibEncoding::kThesis);
  EXPECT_EQ(s.name, "eil51-m5");
  ASSERT_EQ(s.robots.size(), 5u);
  ASSERT_EQ(s.tasks.size(), 55u);  // 50 cities + 5 returns
  for (const Robot& r : s.robots) EXPECT_EQ(r.start, Eigen::Vector3d(37, 52, 0));
  for (int i = 0; i < 5; ++i) {
    const Task& back = s.tasks[50 + i];
    EXPECT_EQ(back.only_robots, std::vector<int>{i});
    EXPECT_EQ(back.prerequisites.size(), 50u);
    EXPECT_EQ(back.location, Eigen::Vector3d(37, 52, 0));
  }
}

TEST(allocation, greedy_reproduces_eil51_m5_section_3_3_1) {
  // Table 3.3: GrdTA on eil51 with 5 salesmen, C = 632.94, F = 799.22 (unrounded Euclidean
  // distances; TSPLIB's nint rounding would give other numbers).
  const Scenario s = tsplib_scenario(read_tsplib(kEil51), 5, TsplibEncoding::kThesis);
  const Solution g = greedy_allocate(AllocationProblem(s, {}));
  EXPECT_EQ(g.eval.allocated, 55);
  EXPECT_LT(std::abs(g.eval.total_cost - 632.94), 0.005);
  EXPECT_LT(std::abs(g.eval.objective - 799.22), 0.005);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(g.sequences[i].back(), 50 + i);  // each robot returns
}

TEST(allocation, tsplib_yaml_round_trip_gives_the_same_greedy) {
  // The CLI path: encoding -> to_yaml -> scenario reader (with the default Table A.9).
  const Scenario s = tsplib_scenario(read_tsplib(kEil51), 5, TsplibEncoding::kThesis);
  const Scenario back = parse_scenario(to_yaml(s), std::string(TCF_ALLOCATION_DATA_DIR) + "/x");
  const Solution a = greedy_allocate(AllocationProblem(s, {}));
  const Solution b = greedy_allocate(AllocationProblem(back, {}));
  EXPECT_EQ(a.sequences, b.sequences);
  EXPECT_DOUBLE_EQ(a.eval.objective, b.eval.objective);
}

TEST(allocation, tsplib_mtsp_encoding_returns_to_start) {
  const Scenario s = tsplib_scenario(read_tsplib(kEil51), 5, TsplibEncoding::kMtsp);
  EXPECT_TRUE(s.return_to_start);
  EXPECT_EQ(s.tasks.size(), 50u);
  // One robot doing cities 1 and 2 (nodes 2, 3): 37,52 -> 49,49 -> 52,64 -> 37,52.
  Scenario one = s;
  one.tasks.resize(2);
  one.robots.resize(1);
  const Solution g = greedy_allocate(AllocationProblem(one, {}));
  const double expected = std::hypot(12, 3) + std::hypot(3, 15) + std::hypot(15, 12);
  EXPECT_NEAR(g.eval.total_cost, expected, 1e-12);
}

void expect_error(const std::string& text, const std::string& message) {
  try {
    parse_tsplib(text, "bad.tsp");
    FAIL() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(allocation, tsplib_rejects_bad_files_naming_the_line) {
  const std::string head = "NAME : t\nTYPE : TSP\nDIMENSION : 2\nEDGE_WEIGHT_TYPE : EUC_2D\n";
  expect_error(head + "NODE_COORD_SECTION\n1 0 0\n2 1\n",
               "bad.tsp:7: NODE_COORD_SECTION: expected 'node x y', got '2 1'");
  expect_error(head + "NODE_COORD_SECTION\n1 0 0\n3 1 1\n",
               "bad.tsp:7: node 3 outside 1..2 (DIMENSION)");
  expect_error(head + "NODE_COORD_SECTION\n1 0 0\n1 1 1\n", "bad.tsp:7: node 1 given twice");
  expect_error(head + "NODE_COORD_SECTION\n1 0 0\nEOF\n",
               "bad.tsp:7: NODE_COORD_SECTION has 1 of 2 nodes");
  expect_error("NAME : t\nEDGE_WEIGHT_TYPE : GEO\n",
               "bad.tsp:2: EDGE_WEIGHT_TYPE: 'GEO' unsupported (only EUC_2D)");
  expect_error("NAME : t\nNODE_COORD_SECTION\n", "bad.tsp:2: NODE_COORD_SECTION before DIMENSION");
  expect_error("NAME : t\nTYPE : ATSP\n", "bad.tsp:2: TYPE: 'ATSP' is not TSP");
}

}  // namespace
}  // namespace tcf::alloc
