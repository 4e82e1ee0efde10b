// The stall detector: a robot on a 100 km leg makes progress the whole way (the old rule,
// no task done in 600 s, called that a stall); a robot circling its goal or parked makes
// none, and the mission is stalled exactly one window after the last progress.
#include "coordinator/mission/progress_watch.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tcf::mission {
namespace {

TEST(ProgressWatch, ALongLegIsProgressAllTheWay) {
  ProgressWatch watch(600.0);
  watch.observe_done(18, 0.0);
  // A UAV at 5 m/s towards a task 100 km away, seen once a second for 3000 s.
  for (int t = 0; t <= 3000; ++t) {
    watch.observe(0, {904, TaskPhase::kTravelling, 100000.0 - 5.0 * t}, t);
    watch.observe(1, {-1, TaskPhase::kUnassigned, 0.0}, t);  // done with its sequence
    ASSERT_FALSE(watch.stalled(t)) << t;
  }
  EXPECT_DOUBLE_EQ(watch.last_progress_s(), 3000.0);
}

TEST(ProgressWatch, CirclingRobotStallsOneWindowAfterItsLastGain) {
  ProgressWatch watch(600.0);
  watch.observe_done(3, 0.0);
  // Travels 10 s towards its goal (10 m -> 5 m), then circles it at 1.5 m to 2.5 m.
  for (int t = 0; t <= 10; ++t) watch.observe(7, {1905, TaskPhase::kTravelling, 10.0 - 0.5 * t}, t);
  EXPECT_DOUBLE_EQ(watch.last_progress_s(), 10.0);
  for (int t = 11; t < 610; ++t) {
    watch.observe(7, {1905, TaskPhase::kTravelling, 2.0 + 0.5 * std::sin(t)}, t);
    ASSERT_FALSE(watch.stalled(t)) << t;
  }
  // 2.0 - 0.5 < 5.0 - 0.1 was a gain the first time only (at t = 11 .. when it got there).
  const double last = watch.last_progress_s();
  EXPECT_LT(last, 20.0);
  EXPECT_TRUE(watch.stalled(last + 600.0));
  EXPECT_FALSE(watch.stalled(last + 599.9));
}

TEST(ProgressWatch, PhaseChangesAndDoneTasksAreProgressActiveTimeIsNot) {
  ProgressWatch watch(100.0);
  watch.observe(0, {5, TaskPhase::kTravelling, 3.0}, 0.0);
  watch.observe(0, {5, TaskPhase::kActive, 0.0}, 40.0);  // arrived: progress
  EXPECT_DOUBLE_EQ(watch.last_progress_s(), 40.0);
  watch.observe(0, {5, TaskPhase::kActive, 1.5}, 90.0);  // patrolling: no progress
  watch.observe(0, {5, TaskPhase::kActive, 0.2}, 139.0);
  EXPECT_FALSE(watch.stalled(139.0));
  EXPECT_TRUE(watch.stalled(140.0));
  watch.observe_done(1, 141.0);
  EXPECT_FALSE(watch.stalled(141.0));
  watch.observe_done(1, 200.0);  // the same count: nothing new
  EXPECT_DOUBLE_EQ(watch.last_progress_s(), 141.0);
  watch.observe(0, {6, TaskPhase::kTravelling, 9.0}, 230.0);  // next task
  EXPECT_DOUBLE_EQ(watch.last_progress_s(), 230.0);
  watch.observe(0, {6, TaskPhase::kTravelling, 8.95}, 235.0);  // less than min_gain_m
  EXPECT_DOUBLE_EQ(watch.last_progress_s(), 230.0);
}

}  // namespace
}  // namespace tcf::mission
