#include "dashboard/state/recording.hpp"

#include <fmt/format.h>

#include "common/core/error.hpp"
#include "dashboard/state/message_json.hpp"

namespace tcf::dash {

Recorder::Recorder(const std::string& path) : path_(path), file_(path, std::ios::trunc) {
  if (!file_) throw InputError(fmt::format("{}: cannot open for writing", path));
}

void Recorder::write(const Message& message, double wall_s) {
  nlohmann::json line = to_json(message);
  line["wall_s"] = wall_s;
  file_ << line.dump() << '\n';
  file_.flush();
}

std::vector<RecordedMessage> read_recording(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InputError(fmt::format("{}: cannot open", path));
  std::vector<RecordedMessage> out;
  std::string text;
  int line_number = 0;
  while (std::getline(file, text)) {
    ++line_number;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      const auto line = nlohmann::json::parse(text);
      RecordedMessage recorded{0.0, message_from_json(line)};
      if (line.contains("wall_s") && line["wall_s"].is_number()) {
        recorded.wall_s = line["wall_s"].get<double>();
      }
      out.push_back(std::move(recorded));
    } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e999
      throw InputError(fmt::format("{}:{}: not JSON ({})", path, line_number, e.what()));
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}:{}: {}", path, line_number, e.what()));
    }
  }
  return out;
}

}  // namespace tcf::dash
