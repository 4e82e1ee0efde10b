// The coordinator's mission book: status bookkeeping, re-plans moving tasks (stale statuses
// ignored), cancellations taking their dependants, unallocatable tasks, completion.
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
  EXPECT_FALSE(tracker.on_status(0, 0, 1, TaskPhase::kActive, 10, -1));
  EXPECT_FALSE(tracker.on_status(0, 0, 1, TaskPhase::kDone, 10, 25));
  EXPECT_FALSE(tracker.on_status(0, 0, 1, TaskPhase::kActive, -1, -1));  // late, ignored
  EXPECT_EQ(tracker.find(0)->phase, TaskPhase::kDone);
  EXPECT_EQ(tracker.find(0)->start_step, 10);
  EXPECT_EQ(tracker.find(0)->finish_step, 25);
  EXPECT_EQ(tracker.done_count(), 1);
}

TEST(MissionTracker, RejectsUnknownTaskAndWrongRobot) {
  MissionTracker tracker(chain(), kSequences);
  EXPECT_EQ(tracker.on_status(999, 0, 1, TaskPhase::kDone, 1, 2), "unknown task id 999");
  EXPECT_EQ(tracker.on_status(2, 0, 1, TaskPhase::kDone, 1, 2),
            "task 2 is not in robot 0's sequence");
  EXPECT_EQ(tracker.on_done(999), "unknown task id 999");
  EXPECT_EQ(tracker.done_count(), 0);
}

TEST(MissionTracker, ReplanMovesTasksAndIgnoresStatusesOfTheOlderPlan) {
  MissionTracker tracker(chain(), kSequences);
  ASSERT_FALSE(tracker.on_status(0, 0, 1, TaskPhase::kTravelling, -1, -1));
  tracker.set_plan(2, {{1, {0, 2, 3}}});  // r0 lost: its open task 0 goes to r1
  EXPECT_EQ(tracker.find(0)->robot, 1);
  EXPECT_EQ(tracker.find(0)->phase, TaskPhase::kAssigned);  // starts again on r1
  EXPECT_EQ(tracker.find(0)->assigned_to, (std::vector<int>{0, 1}));
  EXPECT_FALSE(tracker.on_status(0, 0, 1, TaskPhase::kActive, 5, -1));  // stale: plan 1
  EXPECT_EQ(tracker.find(0)->phase, TaskPhase::kAssigned);
  EXPECT_FALSE(tracker.on_status(0, 1, 2, TaskPhase::kActive, 9, -1));
  EXPECT_EQ(tracker.find(0)->phase, TaskPhase::kActive);
  EXPECT_EQ(tracker.find(0)->start_step, 9);
  EXPECT_EQ(tracker.unfinished_of(1), (std::vector<int>{0, 2, 3}));
}

TEST(MissionTracker, CancelTakesEveryOpenDependantWithItAndSaysWhy) {
  MissionTracker tracker(chain(), kSequences);
  EXPECT_EQ(tracker.cancel(0, "cancelled (r-1)"), (std::vector<int>{0, 2, 3}));
  EXPECT_EQ(tracker.find(0)->reason, "cancelled (r-1)");
  EXPECT_EQ(tracker.find(3)->reason, "its prerequisite 2 was cancelled");
  EXPECT_EQ(tracker.count(TaskPhase::kCancelled), 3);
  ASSERT_FALSE(tracker.on_done(1));
  EXPECT_EQ(tracker.cancel(1, "late"), (std::vector<int>{}));  // done: nothing to cancel
  tracker.mark_unallocatable(4, "no live robot is suitable");
  EXPECT_TRUE(tracker.completed());  // every allocatable task is done
}

TEST(MissionTracker, AddedTaskIsBookedAndItsDependantsKnown) {
  MissionTracker tracker(chain(), kSequences);
  Task added;
  added.id = 100;
  added.prerequisites = {4};
  tracker.add_task(added, TaskSource::kRequest, 500);
  EXPECT_EQ(tracker.find(100)->requested_step, 500);
  EXPECT_EQ(tracker.find(100)->phase, TaskPhase::kUnassigned);
  EXPECT_EQ(tracker.cancel(4, "x"), (std::vector<int>{4, 100}));
}

TEST(MissionTracker, CompletedOnlyWhenEveryScenarioTaskIsDone) {
  MissionTracker tracker(chain(), kSequences);
  for (const int id : {0, 1, 2, 3}) ASSERT_FALSE(tracker.on_done(id));
  EXPECT_FALSE(tracker.completed());  // task 4 was never assigned
  ASSERT_FALSE(tracker.on_done(4));
  EXPECT_TRUE(tracker.completed());
}

}  // namespace
}  // namespace tcf::mission
