#pragma once
// The DDS domain id of every test that joins DDS, in one list, so that two tests can never
// share a domain by accident: ctest runs tests in parallel, and two missions in one domain
// read each other's truth and commands. Each constant is defined once in the list below;
// the static_asserts fail the build when two ids are equal or one is beyond the --domain
// range (Cyclone's port mapping, 7400 + 250 id, reaches id 230 at most). A new test adds
// its constant here. Domains 178 and 179 are passed in tests/fleet/CMakeLists.txt,
// 30 in tests/chaos, 184 in tests/trajectory.
#include <cstddef>
#include <iterator>

// X(name, id) for every domain; the folder of the tests in each group.
#define TCF_TEST_DDS_DOMAINS(X)                                  \
  /* tests/online restart_test */                                \
  X(kRestartSimClean, 20)                                        \
  X(kRestartSimKilled, 21)                                       \
  X(kRestartHostsClean, 22)                                      \
  X(kRestartHostsSimKilled, 23)                                  \
  X(kRestartSimNoRespawn, 24)                                    \
  /* tests/online agent_restart_test */                          \
  X(kAgentRestartUavClean, 130)                                  \
  X(kAgentRestartUavKilled, 131)                                 \
  X(kAgentRestartHostClean, 132)                                 \
  X(kAgentRestartHostKilled, 133)                                \
  /* tests/scale */                                              \
  X(kScaleOneProcess, 113)                                       \
  X(kScaleGrouped, 114)                                          \
  X(kScaleHundredRobots, 115)                                    \
  X(kScaleSeedSeven, 116)                                        \
  X(kScaleUnbatched, 117)                                        \
  X(kScaleKilledHost, 118)                                       \
  /* tests/dds */                                                \
  X(kDdsLatched, 140)                                            \
  X(kDdsKeepLast, 141)                                           \
  X(kDdsWaitTimeout, 142)                                        \
  X(kDdsTaskStatusHistory, 100)                                  \
  X(kDdsArrivalGate, 143)                                        \
  /* tests/security: secure_remote_checks_test */                \
  X(kSecureRemotePlain, 150)                                     \
  X(kSecureRemote, 151)                                          \
  /* tests/integration */                                        \
  X(kMission6T2R, 160)                                           \
  X(kMission11T2R, 161)                                          \
  X(kMission16T3R, 162)                                          \
  X(kMission31T6R50, 163)                                        \
  X(kDeterminism11T2R, 164)                                      \
  X(kDeterminism31T6R50, 165)                                    \
  X(kMission6T2RAsThesis, 166)                                   \
  X(kFaultKilledAgent, 167)                                      \
  X(kFaultClean, 168)                                            \
  X(kFaultMalformed, 169)                                        \
  X(kOrderAgentsFirst, 170)                                      \
  X(kOrderCoordinatorFirst, 171)                                 \
  X(kAerial16T3R, 172)                                           \
  X(kAerialRb5, 173)                                             \
  X(kNeverAnnounce, 174)                                         \
  X(kEnvironmentWarehouse, 175)                                  \
  X(kEnvironmentCampus, 176)                                     \
  X(kEnvironmentCampusDetours, 177)                              \
  X(kEnvironmentWarehouseFail, 183)                              \
  X(kEnvironmentCampusFail, 85)                                  \
  /* tests/trajectory/CMakeLists.txt (compact_mission_test.sh) */ \
  X(kCompactTrajectory, 184)                                     \
  /* tests/chaos/CMakeLists.txt (scripts/chaos.sh) */            \
  X(kChaosShort, 30)                                             \
  /* tests/fleet/CMakeLists.txt (launch.sh bad input) */         \
  X(kLaunchBadAgentFlag, 178)                                    \
  X(kLaunchBadSimFlag, 179)                                      \
  /* tests/dashboard, tests/plot */                              \
  X(kDashboardMission, 180)                                      \
  X(kDashboardBrowser, 181)                                      \
  X(kDashboardSubscriberOnly, 182)                               \
  X(kPlotRb5, 186)                                               \
  X(kDashboardRb5Pois, 188)                                      \
  X(kDashboardReplanLive, 223)                                   \
  X(kDashboardCampusPaths, 65)                                   \
  /* tests/online */                                             \
  X(kReplanLost0, 190)                                           \
  X(kReplanLost1, 191)                                           \
  X(kReplanLost2, 192)                                           \
  X(kReplanRepeatFirst, 193)                                     \
  X(kReplanRepeatSecond, 194)                                    \
  X(kReplanKilledAgent, 195)                                     \
  X(kRequestClean, 196)                                          \
  X(kRequestRejected, 197)                                       \
  X(kRequestTimeLimit, 53)                                       \
  X(kNoProgressReport, 54)                                       \
  X(kRequestAdded, 198)                                          \
  X(kRequestEventsFirst, 199)                                    \
  X(kRequestEventsSecond, 200)                                   \
  X(kRespawnClean, 202)                                          \
  X(kRespawnKilled, 203)                                         \
  X(kRespawnNoRespawn, 204)                                      \
  X(kRespawnReplansClean, 185)                                   \
  X(kRespawnReplansKilled, 187)                                  \
  X(kRespawnLostPoisClean, 105)                                  \
  X(kRespawnLostPoisKilled, 106)                                 \
  X(kDdsLatchedHistory, 107)                                     \
  X(kPoiTasks, 205)                                              \
  X(kRequestBurst, 52)                                           \
  /* tests/hosts */                                              \
  X(kHosts6T2RLoopback, 210)                                     \
  X(kHosts6T2RLossy, 211)                                        \
  X(kHosts16T3RLoopback, 212)                                    \
  X(kHosts16T3RLossy, 213)                                       \
  X(kHostsSigkill, 214)                                          \
  X(kHostsPartition, 215)                                        \
  X(kHostsWithoutRoot, 216)                                      \
  X(kHostsNetem, 229)                                            \
  /* tests/record (mission_mcap_test.sh, foxglove_live_test.sh) */ \
  X(kRecordMission, 228)                                         \
  X(kRecordMissionCampus, 70)                                    \
  X(kRecordFoxgloveLive, 225)                                    \
  X(kRecordFoxgloveStall, 207)                                   \
  X(kRecordIdentical, 209)                                       \
  /* tests/security: secure_mission_test, secure_clients_test */ \
  X(kSecurePlainCapture, 217)                                    \
  X(kSecureCapture, 218)                                         \
  X(kSecureIntrudersPlain, 219)                                  \
  X(kSecureIntruders, 220)                                       \
  X(kSecureLossyHosts, 221)                                      \
  X(kSecureLossyHostsPlain, 222)                                 \
  X(kSecureClientsDashboard, 224)                                \
  X(kSecureClientsReference, 226)                                \
  X(kSecureClientsUnpermitted, 227)

namespace tcf::test::domain {

#define TCF_TEST_DOMAIN_CONSTANT(name, id) inline constexpr int name = id;
TCF_TEST_DDS_DOMAINS(TCF_TEST_DOMAIN_CONSTANT)
#undef TCF_TEST_DOMAIN_CONSTANT

#define TCF_TEST_DOMAIN_ID(name, id) id,
/// Every id of the list, in list order.
inline constexpr int kAll[] = {TCF_TEST_DDS_DOMAINS(TCF_TEST_DOMAIN_ID)};
#undef TCF_TEST_DOMAIN_ID

constexpr bool all_distinct() {
  for (std::size_t i = 0; i < std::size(kAll); ++i) {
    for (std::size_t j = i + 1; j < std::size(kAll); ++j) {
      if (kAll[i] == kAll[j]) return false;
    }
  }
  return true;
}

constexpr bool all_in_range() {
  for (const int id : kAll) {
    if (id < 1 || id > 230) return false;
  }
  return true;
}

static_assert(all_distinct(), "two tests share a DDS domain: give the new one an unused id");
static_assert(all_in_range(), "a test's DDS domain is outside 1..230 (the --domain range)");

}  // namespace tcf::test::domain
