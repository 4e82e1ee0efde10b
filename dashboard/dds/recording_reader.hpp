#pragma once
// Reads a mission recording (`dashboard --record FILE.mcap`, or launch.sh's mission.mcap)
// back into the dashboard's messages: every `cdr` channel whose schema is a TCF IDL type
// (recorded_sample.hpp); the Foxglove views (/tf, /scene, /log) and camera images are
// derived from those and skipped. Messages come in log-time order (the sim's clock), the
// samples of one step in the order a live poll takes their topics.
#include <string>
#include <vector>

#include "dashboard/state/messages.hpp"

namespace tcf::dash {

/// Throws tcf::InputError "FILE: offset N: reason" for a file that is not MCAP, truncated or
/// corrupt (CRCs), and "FILE: channel 'T' message S: reason" for a sample that does not
/// decode or fails the live checks.
std::vector<RecordedMessage> read_recording(const std::string& path);
/// The same on a file's bytes in memory; `name` stands for the file in errors.
std::vector<RecordedMessage> read_recording_bytes(std::string bytes, const std::string& name);

}  // namespace tcf::dash
