// sim/host_claims: which agent host has which robots; scenario order differs from id order.
#include "sim/host_claims.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace tcf::sim {
namespace {

using Outcome = HostClaims::Outcome;

TEST(HostClaims, AHostTakesFreeRobotsAndMapsThemToScenarioIndices) {
  HostClaims claims({7, 3, 5, 1});  // scenario order, not id order
  const std::vector<int> ids = {3, 5, 7};
  EXPECT_EQ(claims.claim(3, ids).outcome, Outcome::kAccepted);
  ASSERT_EQ(claims.size(), 1u);
  EXPECT_EQ(claims.host(0).indices, std::vector<int>({1, 2, 0}));  // same order as the ids
  EXPECT_EQ(claims.host_of(0), 0);
  EXPECT_EQ(claims.host_of(1), 0);
  EXPECT_EQ(claims.host_of(2), 0);
  EXPECT_EQ(claims.host_of(3), -1);  // robot 1 keeps its own topics
  EXPECT_EQ(claims.index_of(1), 3);
  EXPECT_EQ(claims.index_of(4), -1);
}

TEST(HostClaims, RepeatsAreNotNewsAndConflictsAreRefusedWithTheReason) {
  HostClaims claims({0, 1, 2, 3});
  const std::vector<int> first = {0, 1}, other = {0, 1, 2}, overlap = {1, 2}, free = {2, 3};
  ASSERT_EQ(claims.claim(0, first).outcome, Outcome::kAccepted);
  EXPECT_EQ(claims.claim(0, first).outcome, Outcome::kRepeated);
  const auto changed = claims.claim(0, other);
  EXPECT_EQ(changed.outcome, Outcome::kRefused);
  EXPECT_EQ(changed.reason, "host 0 already has robots 0,1");
  const auto taken = claims.claim(1, overlap);
  EXPECT_EQ(taken.outcome, Outcome::kRefused);
  EXPECT_EQ(taken.reason, "robot 1 is hosted by host 0");
  EXPECT_EQ(claims.host_of(2), -1) << "a refused claim takes nothing";
  EXPECT_EQ(claims.find(1), nullptr) << "refused hosts are not found";
  EXPECT_EQ(claims.claim(2, free).outcome, Outcome::kAccepted);
  ASSERT_NE(claims.find(2), nullptr);
  EXPECT_EQ(claims.find(2)->indices, std::vector<int>({2, 3}));
  EXPECT_EQ(claims.size(), 2u);
  const std::vector<int> unknown = {9};
  EXPECT_EQ(claims.claim(9, unknown).reason, "robot 9 is not in the scenario");
}

}  // namespace
}  // namespace tcf::sim
