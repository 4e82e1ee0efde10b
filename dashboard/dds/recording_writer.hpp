#pragma once
// Messages (a synthetic mission, a test's fixture) written as the recording a live
// `dashboard --record` would have made of them: each as its raw DDS sample (message_cdr.hpp)
// stamped with its own step or else the newest step before it (task statuses, sequences and
// mission status keep no step in the dashboard's messages), through the MCAP recorder.
#include <string>
#include <vector>

#include "dashboard/state/messages.hpp"

namespace tcf::dash {

/// Throws tcf::InputError naming `path` if it cannot be written.
void write_recording(const std::string& path, const std::vector<Message>& messages);

}  // namespace tcf::dash
