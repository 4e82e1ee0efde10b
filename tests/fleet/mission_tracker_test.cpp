// The coordinator's mission book: status bookkeeping, lost robots failing their tasks and
// everything that needs them, completion.
#include "coordinator/mission/mission_tracker.hpp"

#include <gtest/gtest.h>

namespace tcf::mission {
namespace {

// Tasks 0..4; 2 needs 0, 3 needs 2, 4 needs nothing. r0: [0, 1], r1: [2, 3], 4 unassigned.
Scenario chain() {
  Scenario s;
  for (int id = 0; id < 5; ++id) {
    Task t;
    t.id = id;
    s.tasks.push_back(t);
  }
  s.tasks[2].prerequisites = {0};
  s.tasks[3].prerequisites = {2};
  return s;
}

const std::map<int, std::vector<int>> kSequences = {{0, {0, 1}}, {1, {2, 3}}};

TEST(MissionTracker, AssignsFromSequencesAndMovesStatesForwardOnly) {
  MissionTracker tracker(chain(), kSequences);
  EXPECT_EQ(tracker.assigned_count(), 4);
  EXPECT_EQ(tracker.find(4)->phase, TaskPhase::kUnassigned);
  EXPECT_FALSE(tracker.on_status(0, 0, TaskPhase::kActive, 10, -1));
  EXPECT_FALSE(tracker.on_status(0, 0, TaskPhase::kDone, 10, 25));
  EXPECT_FALSE(tracker.on_status(0, 0, TaskPhase::kActive, -1, -1));  // late, ignored
  EXPECT_EQ(tracker.find(0)->phase, TaskPhase::kDone);
  EXPECT_EQ(tracker.find(0)->start_step, 10);
  EXPECT_EQ(tracker.find(0)->finish_step, 25);
  EXPECT_EQ(tracker.done_count(), 1);
}

TEST(MissionTracker, RejectsUnknownTaskAndWrongRobot) {
  MissionTracker tracker(chain(), kSequences);
  EXPECT_EQ(tracker.on_status(999, 0, TaskPhase::kDone, 1, 2), "unknown task id 999");
  EXPECT_EQ(tracker.on_status(2, 0, TaskPhase::kDone, 1, 2), "task 2 is not in robot 0's sequence");
  EXPECT_EQ(tracker.on_done(999), "unknown task id 999");
  EXPECT_EQ(tracker.done_count(), 0);
}

TEST(MissionTracker, LostRobotFailsItsUnfinishedTasksAndTheirDependants) {
  MissionTracker tracker(chain(), kSequences);
  ASSERT_FALSE(tracker.on_done(1));  // r0 finished task 1 but not task 0
  const std::vector<int> failed = tracker.on_robot_lost(0);
  // 0 (r0, unfinished), then 2 (needs 0) and 3 (needs 2) on r1.
  EXPECT_EQ(failed, (std::vector<int>{0, 2, 3}));
  EXPECT_EQ(tracker.find(1)->phase, TaskPhase::kDone);
  EXPECT_EQ(tracker.unfinished_of(0), (std::vector<int>{0}));
  EXPECT_TRUE(tracker.resolved());
  EXPECT_FALSE(tracker.completed());
  EXPECT_EQ(tracker.failed_count(), 3);
}

TEST(MissionTracker, CompletedOnlyWhenEveryScenarioTaskIsDone) {
  MissionTracker tracker(chain(), kSequences);
  for (const int id : {0, 1, 2, 3}) ASSERT_FALSE(tracker.on_done(id));
  EXPECT_TRUE(tracker.resolved());
  EXPECT_FALSE(tracker.completed());  // task 4 was never assigned
  ASSERT_FALSE(tracker.on_done(4));
  EXPECT_TRUE(tracker.completed());
}

}  // namespace
}  // namespace tcf::mission
