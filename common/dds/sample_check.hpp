#pragma once
// Validation of a sample by its own content, for readers that have no scenario to check ids
// against: every sample the dashboard subscribes to (dashboard/dds/fleet_subscriber.hpp),
// mission/status as the sim reads it, mission/task_request_reply as `tcf request` reads it.
// Pure (no DDS call) so that libFuzzer drives it (tests/fuzz/fuzz_dds_samples.cpp). Ids are
// checked for range (>= 0, or -1 where the IDL says "none"), not membership; what passes has
// no NaN, no unknown enum value and no oversize list or text.
#include <cstddef>
#include <optional>
#include <string>

#include "common/dds/messages.hpp"

namespace tcf::dds {

/// Longest sequence accepted (tasks, robots, id lists), elements; a fleet of thousands of
/// robots and tasks stays far below it.
inline constexpr std::size_t kMaxSampleItems = 100000;
/// Longest free text accepted (reasons, scenario and algorithm names), characters.
inline constexpr std::size_t kMaxSampleTextChars = 65536;
/// Largest tag36h11 code id (0..586).
inline constexpr int kMaxPoiTagId = 586;

/// Whether a received enum (any 32-bit value) is one of AgentPhase's.
bool known(tcf_msg_AgentPhase p);
/// The checks of a sim/truth snapshot's own fields (step, plan, time, separation), which the
/// dashboard and the system monitor share; nullopt when they are valid.
std::optional<std::string> check_truth_header(const tcf_msg_TruthSnapshot& m);

/// Why the sample is rejected (the field and the reason), or nullopt when it is valid.
std::optional<std::string> check_sample(const tcf_msg_RobotAnnounce& m);
std::optional<std::string> check_sample(const tcf_msg_RobotState& m);
std::optional<std::string> check_sample(const tcf_msg_RobotPath& m);
std::optional<std::string> check_sample(const tcf_msg_TaskSequence& m);
std::optional<std::string> check_sample(const tcf_msg_TaskStatus& m);
std::optional<std::string> check_sample(const tcf_msg_MissionStatus& m);
std::optional<std::string> check_sample(const tcf_msg_PoiEstimate& m);
std::optional<std::string> check_sample(const tcf_msg_TruthSnapshot& m);
std::optional<std::string> check_sample(const tcf_msg_MissionReplan& m);
std::optional<std::string> check_sample(const tcf_msg_TaskRequestReply& m);

}  // namespace tcf::dds
