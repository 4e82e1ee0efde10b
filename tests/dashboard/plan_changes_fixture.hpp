#pragma once
// Plan changes on top of the fixture mission (mission_fixture.hpp: plan 1 gives r0 T0 and
// T2, r1 T1; T0 and T1 are done by step 30): the messages a re-plan after a robot loss, a
// run-time request, a POI-made task, a cancel and an unallocatable task bring.
#include <vector>

#include "tests/dashboard/mission_fixture.hpp"

namespace tcf::dash::test {

/// The fixture's T2 (patrol of side 0.5 around (4, 4), after T1).
inline TaskSpecMsg fixture_t2() {
  TaskGeometry patrol;
  patrol.side_m = 0.5;
  return {2, "D", 4.0, 4.0, 0.0, 2.0, {1}, patrol};
}

/// A truth snapshot at `step` with r0 lost.
inline TruthMsg truth_r0_lost(long long step) {
  TruthMsg t = truth(step, 2.0, 5.0);
  t.plan_id = 2;
  t.robots[0].lost = true;
  return t;
}

/// r0 is lost at step 40; plan 2 moves its open T2 to r1 (T1 done, so r1's tail is T2).
inline std::vector<Message> loss_replan_messages() {
  return {truth_r0_lost(40), ReplanMsg{2, 40, "robot 0 lost", {2}, {}, {}, {}, 0.0123},
          SequenceMsg{1, 2, 9.0, false, {fixture_t2()}}};
}

}  // namespace tcf::dash::test
