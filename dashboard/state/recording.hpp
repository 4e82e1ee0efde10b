#pragma once
// Recordings: every message the dashboard saw, one JSON object a line (message_json.hpp),
// with the wall-clock seconds since the recording started. --record writes one,
// --replay plays one back without DDS.
#include <fstream>
#include <string>
#include <vector>

#include "dashboard/state/messages.hpp"

namespace tcf::dash {

struct RecordedMessage {
  double wall_s = 0.0;  ///< seconds since the recording started, >= 0
  Message message;
};

/// Appends messages to a JSON-lines file, flushed after every line.
class Recorder {
 public:
  /// Creates or truncates `path`; throws tcf::InputError naming it if it cannot.
  explicit Recorder(const std::string& path);
  void write(const Message& message, double wall_s);

 private:
  std::string path_;
  std::ofstream file_;
};

/// Reads a recording; blank lines are skipped. Throws tcf::InputError "path:line: reason".
std::vector<RecordedMessage> read_recording(const std::string& path);

}  // namespace tcf::dash
