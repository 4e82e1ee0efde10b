#include "common/trajectory/trajectory_step.hpp"

#include <fmt/format.h>

#include <array>
#include <iterator>

#include "common/core/error.hpp"

namespace tcf::trajectory {
namespace {
constexpr std::array<const char*, 4> kPhaseNames = {"idle", "travelling", "waiting", "active"};

// JSON string with the few escapes a reason text can need.
void append_quoted(std::string& out, const std::string& text) {
  out += '"';
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
      continue;
    }
    out += c;
  }
  out += '"';
}
}  // namespace

const char* phase_name(Phase phase) { return kPhaseNames.at(static_cast<std::size_t>(phase)); }

Phase phase_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kPhaseNames.size(); ++i) {
    if (name == kPhaseNames[i]) return static_cast<Phase>(i);
  }
  throw InputError("trajectory: unknown phase '" + std::string(name) + "'");
}

void append_json_line(std::string& line, const StepRecord& step) {
  auto out = std::back_inserter(line);
  fmt::format_to(out, "{{\"step\":{},\"t\":{},", step.step, step.t_s);
  if (step.end_reason) {
    line += "\"end\":";
    append_quoted(line, *step.end_reason);
    line += ',';
  }
  line += "\"robots\":[";
  for (std::size_t i = 0; i < step.robots.size(); ++i) {
    const RobotRecord& r = step.robots[i];
    if (i > 0) line += ',';
    fmt::format_to(out,
                   "{{\"id\":{},\"x\":{},\"y\":{},\"z\":{},\"yaw\":{},\"vx\":{},\"vy\":{},"
                   "\"vz\":{},\"wz\":{},\"task\":{},\"phase\":\"{}\",\"lost\":{},\"done\":[",
                   r.id, r.x_m, r.y_m, r.z_m, r.yaw_rad, r.vx_mps, r.vy_mps, r.vz_mps, r.wz_radps,
                   r.task_id, phase_name(r.phase), r.lost ? "true" : "false");
    for (std::size_t d = 0; d < r.done_now.size(); ++d) {
      if (d > 0) line += ',';
      fmt::format_to(out, "{}", r.done_now[d]);
    }
    line += "]}";
  }
  line += "]}\n";
}

}  // namespace tcf::trajectory
