// A requested task no live robot can do within the mission's limits is rejected when it is
// requested, with the reason (coordinator/mission/task_reach.hpp), and changes nothing:
// inside an obstacle, in an enclosed room, beyond every robot's remaining range, or past
// the mission's time limit even at top speed. Hand-computed: two UGVs (beta, 0.26 m/s) and
// A1 go-to-goal tasks (no actuation cost), so a task needs exactly its straight distance.
#include <gtest/gtest.h>

#include "common/scenario/scenario_io.hpp"
#include "coordinator/mission/online_mission.hpp"

namespace tcf::mission {
namespace {

TaskRequestIn add(const std::string& id, const std::string& yaml) {
  return TaskRequestIn{id, false, yaml, -1};
}

OnlineMission make_mission(const Scenario& scenario) {
  return OnlineMission(scenario, {{0, {0}}, {1, {}}}, alloc::ProblemOptions{}, 7);
}

// A solid block [10, 14] x [-2, 2] and a closed room (four walls, inside [20, 24] x [-2, 2]).
const char* kWalled = R"(
name: walled
robots:
  - {id: 0, type: beta, start: [0, 0]}
  - {id: 1, type: beta, start: [0, 3]}
tasks:
  - {id: 0, type: A1, location: [5, 0]}
obstacles:
  - {vertices: [[10, -2], [14, -2], [14, 2], [10, 2]]}
  - {vertices: [[19, -3], [25, -3], [25, -2], [19, -2]]}
  - {vertices: [[19, 2], [25, 2], [25, 3], [19, 3]]}
  - {vertices: [[19, -2], [20, -2], [20, 2], [19, 2]]}
  - {vertices: [[24, -2], [25, -2], [25, 2], [24, 2]]}
)";

TEST(RequestReach, AnUnreachablePlaceIsRejectedWithTheReason) {
  const Scenario scenario = parse_scenario(kWalled, "walled.yaml");
  OnlineMission mission = make_mission(scenario);
  EXPECT_EQ(mission.check_and_queue(add("inside", "{id: 10, type: A1, location: [12, 0]}")),
            "task.location: inside obstacles[0] for every robot that may take it");
  EXPECT_EQ(mission.check_and_queue(add("room", "{id: 11, type: A1, location: [22, 0]}")),
            "task: not reachable by any robot that may take it (no path from robot 0's start)");
  EXPECT_FALSE(mission.has_queued());  // rejected: nothing queued
  // Behind the block, free and reachable around it: accepted.
  EXPECT_FALSE(mission.check_and_queue(add("behind", "{id: 12, type: A1, location: [16, 0]}")));
  EXPECT_TRUE(mission.is_queued("behind"));
  EXPECT_EQ(mission.tracker().find(10), nullptr);
  EXPECT_EQ(mission.tracker().find(11), nullptr);
}

// Capacity 20 m and 10 m; robot 1 starts 5 m along x from robot 0.
const char* kRange = R"(
name: range
robots:
  - {id: 0, type: beta, start: [0, 0], capacity: 20}
  - {id: 1, type: beta, start: [5, 0], capacity: 10}
tasks:
  - {id: 0, type: A1, location: [2, 0]}
)";

TEST(RequestReach, ATaskBeyondEveryRobotsRemainingRangeIsRejected) {
  const Scenario scenario = parse_scenario(kRange, "range.yaml");
  OnlineMission mission = make_mission(scenario);
  // (30, 0): robot 0 needs 30 m of 20 (10 short), robot 1 25 m of 10 (15 short).
  EXPECT_EQ(mission.check_and_queue(add("far", "{id: 10, type: A1, location: [30, 0]}")),
            "task: no live robot has the range left for it (capacity): the closest, robot 0, "
            "needs 30.0 m to reach and do it with 20.0 m of its capacity left");
  // (15, 0): robot 1 needs 10 m of 10: exactly in range.
  EXPECT_FALSE(mission.check_and_queue(add("edge", "{id: 11, type: A1, location: [15, 0]}")));
  // After a hold where robot 0 stood at (8, 0) having used 12 m and robot 1 at (5, 0) with
  // 9 m used, (16, 0) needs 8 m of 8 left (robot 0): in range; (17, 0) is 1 m beyond robot
  // 0's and 11 m beyond robot 1's.
  TruthView truth;
  truth.step = 40;
  truth.time_s = 4.0;
  truth.hold = true;
  truth.robots[0].position_m = Eigen::Vector3d(8, 0, 0);
  truth.robots[0].usage_m = 12.0;
  truth.robots[1].position_m = Eigen::Vector3d(5, 0, 0);
  truth.robots[1].usage_m = 9.0;
  mission.on_hold(truth, {});
  EXPECT_FALSE(mission.check_and_queue(add("in", "{id: 12, type: A1, location: [16, 0]}")));
  EXPECT_EQ(mission.check_and_queue(add("out", "{id: 13, type: A1, location: [17, 0]}")),
            "task: no live robot has the range left for it (capacity): the closest, robot 0, "
            "needs 9.0 m to reach and do it with 8.0 m of its capacity left");
  EXPECT_FALSE(mission.is_queued("out"));
}

// 100 s of simulated time; beta drives at most 0.26 m/s.
const char* kTimed = R"(
name: timed
mission: {time_limit_s: 100}
robots:
  - {id: 0, type: beta, start: [0, 0]}
  - {id: 1, type: beta, start: [0, 1]}
tasks:
  - {id: 0, type: A1, location: [2, 0]}
)";

TEST(RequestReach, ATaskNoRobotCanFinishBeforeTheTimeLimitIsRejected) {
  const Scenario scenario = parse_scenario(kTimed, "timed.yaml");
  ASSERT_EQ(scenario.time_limit_s, 100.0);
  EXPECT_EQ(parse_scenario(to_yaml(scenario), "written.yaml").time_limit_s, 100.0);
  OnlineMission mission = make_mission(scenario);
  // The issue's [100000, 1]: robot 1 is 100000 m away, 100000 / 0.26 = 384615.4 s.
  EXPECT_EQ(mission.check_and_queue(add("far", "{id: 10, type: A1, location: [100000, 1]}")),
            "task: no live robot can do it within the mission's time limit of 100 s: the "
            "earliest, robot 1, would finish at 384615.4 s even at its top speed");
  // 26 m at 0.26 m/s: exactly 100 s.
  EXPECT_FALSE(mission.check_and_queue(add("just", "{id: 11, type: A1, location: [26, 0]}")));
  // At a hold at t = 90 s with robot 0 at (20, 0): (23, 0) takes it 11.5 s (101.5 s) and
  // robot 1, still at its start, 23 / 0.26 = 88.5 s from t = 0 (88.5 s, allowed: it
  // may have stood still); (30, 0): robot 0 at 128.5 s, robot 1 at 115.4 s.
  TruthView truth;
  truth.step = 900;
  truth.time_s = 90.0;
  truth.hold = true;
  truth.robots[0].position_m = Eigen::Vector3d(20, 0, 0);
  mission.on_hold(truth, {});
  EXPECT_FALSE(mission.check_and_queue(add("near", "{id: 12, type: A1, location: [23, 0]}")));
  EXPECT_EQ(mission.check_and_queue(add("late", "{id: 13, type: A1, location: [30, 0]}")),
            "task: no live robot can do it within the mission's time limit of 100 s: the "
            "earliest, robot 1, would finish at 115.4 s even at its top speed");
}

TEST(RequestReach, WithoutLimitsAFarTaskIsAccepted) {
  Scenario scenario = parse_scenario(kTimed, "timed.yaml");
  scenario.time_limit_s.reset();
  OnlineMission mission = make_mission(scenario);
  EXPECT_FALSE(mission.check_and_queue(add("far", "{id: 10, type: A1, location: [100000, 1]}")));
}

}  // namespace
}  // namespace tcf::mission
