#include "sim/world/trajectory_log.hpp"

#include <fmt/format.h>

#include <iterator>

#include "common/core/error.hpp"

namespace tcf::sim {
namespace {
// JSON string with the few escapes a reason text can need.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
      continue;
    }
    out += c;
  }
  return out + "\"";
}
}  // namespace

TrajectoryLog::TrajectoryLog(const std::filesystem::path& path) {
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) throw InputError(path.string() + ": cannot create trajectory log");
}

TrajectoryLog::TrajectoryLog(const std::filesystem::path& path, std::uint64_t resume_bytes) {
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error || size < resume_bytes) {
    throw InputError(fmt::format("{}: cannot resume the trajectory log at byte {}: {}",
                                 path.string(), resume_bytes,
                                 error ? error.message() : fmt::format("it has {} bytes", size)));
  }
  // What came after the checkpoint is written again, the same, by the resumed steps.
  std::filesystem::resize_file(path, resume_bytes, error);
  if (error) throw InputError(path.string() + ": cannot truncate: " + error.message());
  file_ = std::fopen(path.c_str(), "a");
  if (file_ == nullptr) throw InputError(path.string() + ": cannot open trajectory log");
  bytes_ = resume_bytes;
}

TrajectoryLog::~TrajectoryLog() {
  if (file_ != nullptr) std::fclose(file_);
}

void TrajectoryLog::write_robots(std::string& line, const World& world,
                                 std::span<const AgentReport> reports) {
  auto out = std::back_inserter(line);
  line += "\"robots\":[";
  const auto& bodies = world.bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Body& b = bodies[i];
    const auto& s = b.state;
    const AgentReport empty;
    const AgentReport& report = i < reports.size() ? reports[i] : empty;
    if (i > 0) line += ',';
    fmt::format_to(out,
                   "{{\"id\":{},\"x\":{},\"y\":{},\"z\":{},\"yaw\":{},\"vx\":{},\"vy\":{},"
                   "\"vz\":{},\"wz\":{},\"task\":{},\"phase\":\"{}\",\"lost\":{},\"done\":[",
                   b.id, s.position_m.x(), s.position_m.y(), s.position_m.z(), s.yaw_rad,
                   s.velocity_mps.x(), s.velocity_mps.y(), s.velocity_mps.z(), s.yaw_rate_radps,
                   report.task_id, report.phase, b.lost ? "true" : "false");
    for (std::size_t d = 0; d < report.done_now.size(); ++d) {
      if (d > 0) line += ',';
      fmt::format_to(out, "{}", report.done_now[d]);
    }
    line += "]}";
  }
  line += ']';
}

void TrajectoryLog::write_step(const World& world, std::span<const AgentReport> reports) {
  std::string line = fmt::format("{{\"step\":{},\"t\":{},", world.step(), world.time_s());
  write_robots(line, world, reports);
  line += "}\n";
  std::fwrite(line.data(), 1, line.size(), file_);
  bytes_ += line.size();
}

void TrajectoryLog::write_end(const World& world, std::span<const AgentReport> reports,
                              const std::string& reason) {
  std::string line = fmt::format("{{\"step\":{},\"t\":{},\"end\":{},", world.step(), world.time_s(),
                                 quoted(reason));
  write_robots(line, world, reports);
  line += "}\n";
  std::fwrite(line.data(), 1, line.size(), file_);
  bytes_ += line.size();
  std::fflush(file_);
}

void TrajectoryLog::flush() { std::fflush(file_); }

}  // namespace tcf::sim
