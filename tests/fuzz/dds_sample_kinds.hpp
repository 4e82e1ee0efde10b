#pragma once
// The sample types of fuzz_dds_samples.cpp: an input's first byte picks one (low bits; bit
// 7 swaps the byte order), and a seed file of each holds that byte and a valid sample.
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/fuzz/cdr_sample.hpp"

namespace tcf::fuzz {

// New kinds go last, before kKinds (seed file names and committed inputs keep their kind).
enum Kind {
  kCommand,
  kControl,
  kSequence,
  kRequest,
  kEstimate,
  kDetections,
  kLocalTruth,
  kAnnounce,  // the system monitor's (coordinator/mission/fleet_sample_check)
  kState,
  kStatus,
  kTruth,
  kDashAnnounce,  // the dashboard's (common/dds/sample_check)
  kDashState,
  kDashSequence,
  kDashTaskStatus,
  kDashMissionStatus,
  kDashPoi,
  kDashTruth,
  kDashReplan,
  kDashReply,
  kCameraFrame,  // the agent's (robot_agent/agent/frame_check)
  kHostHello,    // the batched lockstep's (common/dds/host_check)
  kHostTruth,
  kHostCommands,
  kDashPath,  // the dashboard's fleet/path
  kKinds
};

/// Writes `sample` as the seed of `kind` (DIR/seed_<kind>).
template <class T>
void write_seed(const std::filesystem::path& dir, Kind kind, const T& sample,
                const dds_topic_descriptor_t& desc) {
  std::ofstream(dir / ("seed_" + std::to_string(kind)), std::ios::binary)
      << static_cast<char>(kind) << encode(sample, desc);
}

}  // namespace tcf::fuzz
