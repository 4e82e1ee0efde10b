// The coordinator's changing mission without DDS: scripted events of one step are applied in
// file order (an add then a cancel of it; an add then a dependant of it), and run-time
// requests queued for one hold may build on each other the same way.
#include "coordinator/mission/online_mission.hpp"

#include <gtest/gtest.h>

#include "common/core/error.hpp"
#include "common/scenario/scenario_io.hpp"
#include "coordinator/mission/journal.hpp"

namespace tcf::mission {
namespace {

// Two UGVs, two B tasks; events at step 5: add 50, cancel 50, add 60, add 61 needing 60.
const char* kScenario = R"(
name: events-in-order
robots:
  - {id: 0, type: rho, start: [0, 0]}
  - {id: 1, type: rho, start: [5, 0]}
tasks:
  - {id: 0, type: B, location: [2, 2], width_m: 2}
  - {id: 1, type: B, location: [6, 2], width_m: 2}
events:
  - {step: 5, add: {id: 50, type: B, location: [3, 3], width_m: 2}}
  - {step: 5, cancel: 50}
  - {step: 5, add: {id: 60, type: B, location: [4, 4], width_m: 2}}
  - {step: 5, add: {id: 61, type: B, location: [5, 5], width_m: 2, prerequisites: [60]}}
)";

TruthView truth_at(long long step) {
  TruthView truth;
  truth.step = step;
  truth.hold = true;
  truth.robots[0].position_m = Eigen::Vector3d(0, 0, 0);
  truth.robots[1].position_m = Eigen::Vector3d(5, 0, 0);
  return truth;
}

OnlineMission make_mission(const Scenario& scenario) {
  return OnlineMission(scenario, {{0, {0}}, {1, {1}}}, alloc::ProblemOptions{}, 7);
}

TEST(OnlineMission, SameStepEventsApplyInFileOrder) {
  const Scenario scenario = parse_scenario(kScenario, "events.yaml");
  OnlineMission mission = make_mission(scenario);
  const HoldOutcome out = mission.on_hold(truth_at(5), {});
  ASSERT_TRUE(out.replanned);
  EXPECT_EQ(out.record.added, (std::vector<int>{50, 60, 61}));
  EXPECT_EQ(out.record.cancelled, (std::vector<int>{50}));
  EXPECT_EQ(mission.added_tasks(), (std::vector<int>{50, 60, 61}));
  EXPECT_EQ(mission.tracker().find(50)->phase, TaskPhase::kCancelled);
  EXPECT_EQ(mission.tracker().find(60)->phase, TaskPhase::kAssigned);
  EXPECT_EQ(mission.tracker().find(61)->phase, TaskPhase::kAssigned);
  EXPECT_EQ(out.record.reason.find("skipped"), std::string::npos) << out.record.reason;
  // 61 comes after 60 wherever both went.
  const int r60 = mission.tracker().find(60)->robot, r61 = mission.tracker().find(61)->robot;
  if (r60 == r61) {
    const std::vector<int> seq = mission.tracker().sequence_of(r60);
    EXPECT_LT(std::find(seq.begin(), seq.end(), 60), std::find(seq.begin(), seq.end(), 61));
  }
}

TEST(OnlineMission, QueuedRequestsMayNameTasksAddedBeforeThemInTheSameHold) {
  Scenario scenario = parse_scenario(kScenario, "events.yaml");
  scenario.events.clear();
  OnlineMission mission = make_mission(scenario);
  auto add = [](const std::string& id, const std::string& yaml) {
    return TaskRequestIn{id, false, yaml, -1};
  };
  EXPECT_FALSE(mission.check_and_queue(add("a", "{id: 70, type: B, location: [1, 4]}")));
  EXPECT_FALSE(mission.check_and_queue(TaskRequestIn{"b", true, "", 70}));
  EXPECT_EQ(mission.check_and_queue(TaskRequestIn{"c", true, "", 70}),
            "task_id: task 70 is already cancelled");
  EXPECT_EQ(mission.check_and_queue(add("d",
                                        "{id: 71, type: B, location: [1, 4], "
                                        "prerequisites: [70]}")),
            "task.prerequisites: task 70 is cancelled");
  EXPECT_EQ(mission.check_and_queue(add("e", "{id: 70, type: B, location: [1, 4]}")),
            "task.id: duplicate task id 70");
  EXPECT_TRUE(mission.is_queued("a"));
  EXPECT_FALSE(mission.is_queued("c"));
  const HoldOutcome out = mission.on_hold(truth_at(9), {});
  ASSERT_EQ(out.replies.size(), 2u);
  EXPECT_EQ(out.replies[0].request_id, "a");
  EXPECT_EQ(out.replies[1].request_id, "b");
  EXPECT_EQ(mission.tracker().find(70)->phase, TaskPhase::kCancelled);
  EXPECT_FALSE(mission.has_queued());
}

// A restarted coordinator re-plans with the generator where the killed one left it: the
// journal carries its state (without it the plans after a coordinator kill differed from
// the unkilled run's: chaos, 16T-3R-2UGV).
TEST(OnlineMission, JournalCarriesTheReplanGenerator) {
  const Scenario scenario = parse_scenario(kScenario, "events.yaml");
  OnlineMission killed = make_mission(scenario);
  ASSERT_TRUE(killed.on_hold(truth_at(5), {}).replanned);
  const std::string fresh_state = make_mission(scenario).rng_state();
  ASSERT_NE(killed.rng_state(), fresh_state) << "the re-plan drew nothing from the generator";
  const nlohmann::json journal = journal_to_json({}, killed, alloc::AllocationResult{});
  EXPECT_EQ(journal.at("rng").get<std::string>(), killed.rng_state());
  OnlineMission restarted = make_mission(scenario);
  restore_journal(journal, restarted);
  EXPECT_EQ(restarted.rng_state(), killed.rng_state());
  nlohmann::json broken = journal;
  broken["rng"] = "12 not a generator";
  OnlineMission other = make_mission(scenario);
  EXPECT_THROW(restore_journal(broken, other), InputError);
}

}  // namespace
}  // namespace tcf::mission
