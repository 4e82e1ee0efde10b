#pragma once
// A small hand-made mission, as the dashboard would receive it: 2 robots, 3 tasks, one
// aerial POI tag. Values are chosen so the expected tables can be computed by hand.
#include <vector>

#include "dashboard/state/messages.hpp"

namespace tcf::dash::test {

inline std::array<RobotTypeParams, kRobotTypeCount> fixture_robot_types() {
  std::array<RobotTypeParams, kRobotTypeCount> types{};
  types[static_cast<int>(RobotType::kBeta)].max_speed_mps = 0.5;
  types[static_cast<int>(RobotType::kEpsilon)].max_speed_mps = 0.25;
  return types;
}

inline TruthMsg truth(long long step, double x0, double x1, bool lost1 = false) {
  TruthMsg t;
  t.step = step;
  t.dt_s = 0.1;
  t.time_s = 0.1 * step;
  t.plan_id = 1;
  t.robots = {
      {0, "beta", {x0, 0.0, 0.0, 0.5}, 0.3, 0.16, false, 0, AgentPhase::kActive, 4.0, 4.1},
      {1, "epsilon", {x1, 3.0, 0.0, 1.0}, 0.35, 0.2, lost1, -1, AgentPhase::kIdle, 3.0, 3.0}};
  t.min_separation_m = 2.5;
  t.min_clearance_m = 2.0;
  return t;
}

/// The mission up to step 30: T0 and T1 done, T2 (patrol, side 0.5) assigned to r0.
inline std::vector<Message> fixture_messages() {
  std::vector<Message> m;
  m.push_back(AnnounceMsg{0, "beta", {0.0, 0.0, 0.0, 0.0}, 50.0});
  m.push_back(AnnounceMsg{1, "epsilon", {5.0, 0.0, 0.0, 1.5707963}, 40.0});
  m.push_back(
      MissionStatusMsg{1, MissionState::kAllocating, "fixture", "grdta", 3, 0, 0, 0.0, 0.0, ""});
  TaskGeometry patrol;
  patrol.side_m = 0.5;
  m.push_back(SequenceMsg{
      0,
      1,
      10.0,
      false,
      {{0, "F", 2.0, 0.0, 0.0, 0.0, {}, {}}, {2, "D", 4.0, 4.0, 0.0, 2.0, {1}, patrol}}});
  m.push_back(SequenceMsg{1, 1, 3.0, false, {{1, "F", 5.0, 3.0, 0.0, 0.0, {}, {}}}});
  m.push_back(
      MissionStatusMsg{1, MissionState::kRunning, "fixture", "grdta", 3, 3, 0, 20.0, 13.0, ""});
  m.push_back(truth(0, 0.0, 5.0));
  m.push_back(TaskStatusMsg{1, 1, 1, TaskState::kActive, 3, -1, 0.0});
  m.push_back(TaskStatusMsg{0, 0, 1, TaskState::kActive, 5, -1, 0.0});
  m.push_back(StateMsg{0, 1, 10, {1.0, 0.0, 0.0, 0.0}, 1.0, false, 0, 0});
  m.push_back(TaskStatusMsg{0, 0, 1, TaskState::kDone, 5, 20, 2.0});
  m.push_back(PoiEstimateMsg{0, 3, 1.0, 1.0, 0.0, 3, 25});
  m.push_back(PoiEstimateMsg{1, 3, 2.0, 1.0, 0.0, 1, 26});
  m.push_back(TaskStatusMsg{1, 1, 1, TaskState::kDone, 3, 30, 3.0});
  m.push_back(truth(30, 2.0, 5.0));
  return m;
}

}  // namespace tcf::dash::test
