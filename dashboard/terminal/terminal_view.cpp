#include "dashboard/terminal/terminal_view.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace tcf::dash {
namespace {

std::string fit(std::string line, int width) {
  if (static_cast<int>(line.size()) > width) line.resize(static_cast<std::size_t>(width));
  return line;
}

std::string number_or_dash(bool known, double v, int width, int decimals) {
  if (!known || !std::isfinite(v)) return fmt::format("{:>{}}", "-", width);
  return fmt::format("{:>{}.{}f}", v, width, decimals);
}
std::string number_or_dash(const std::optional<double>& v, int width, int decimals) {
  return number_or_dash(v.has_value(), v.value_or(0.0), width, decimals);
}

std::string header_line(const MissionRow& m) {
  std::string state = m.state;
  std::transform(state.begin(), state.end(), state.begin(), ::toupper);
  return fmt::format("TCF fleet | {} {} plan {} | {} | step {} t={:.1f} s",
                     m.scenario.empty() ? "?" : m.scenario, m.algorithm, m.plan_id, state,
                     std::max<long long>(0, m.step), m.time_s);
}

std::string progress_line(const MissionRow& m) {
  std::string sep = std::isfinite(m.min_separation_m) ? fmt::format("{:.2f} m", m.min_separation_m)
                                                      : std::string("-");
  return fmt::format("done {}/{} ({} assigned) | makespan est {:.1f} s, plan {:.1f} s | min sep {}",
                     m.tasks_done, m.tasks_total, m.tasks_assigned, m.makespan_estimate_s,
                     m.planned_makespan_s, sep);
}

std::string robot_line(const RobotRow& r) {
  const bool known = r.pose.has_value();
  const Pose pose = r.pose.value_or(Pose{});
  const std::string task = r.current_task >= 0 ? fmt::format("T{}", r.current_task) : "-";
  return fmt::format("r{:<4} {:<8}{}{}{} {:<5}{:>8.2f} /{} {:>3}/{:<3} {}", r.id, r.type,
                     number_or_dash(known, pose.x, 8, 2), number_or_dash(known, pose.y, 8, 2),
                     number_or_dash(known, pose.yaw_rad * 180.0 / std::numbers::pi, 5, 0), task,
                     r.usage_m, number_or_dash(r.planned_usage_m, 8, 2), r.tasks_done,
                     r.tasks_total, r.status);
}

std::string task_cell(const TaskRow& t) {
  const std::string robot = t.robot >= 0 ? fmt::format("r{}", t.robot) : "-";
  long long step = -1;
  if (t.state == "done" || t.state == "failed" || t.state == "cancelled") {
    step = t.finish_step;
  } else if (t.state == "active" || t.state == "waiting" || t.state == "travelling") {
    step = t.start_step;
  }
  const std::string when = step >= 0 ? fmt::format("{}", step) : "";
  // "T0  r0  ", "T100 r1 ", "T1003 r1": ids of POI-made tasks run to four digits.
  std::string head = fmt::format("T{:<3}", t.id);
  if (head.back() != ' ') head += ' ';
  return fmt::format("{:<8}{} {:>5}", head + robot, short_state(t.state), when);
}

/// One character after a task cell: what the re-plans did to it (see the section header).
char task_marker(const TaskRow& t) {
  if (t.unallocatable) return '!';
  if (t.previous_robot >= 0) return '>';
  if (t.added) return '+';
  return ' ';
}

std::string replan_line(const ReplanMsg& r) {
  return fmt::format("plan {} @{} mv {} add {} cncl {} unal {} {:.1f} ms: {}", r.plan_id, r.step,
                     r.tasks_moved.size(), r.tasks_added.size(), r.tasks_cancelled.size(),
                     r.unallocatable.size(), r.runtime_s * 1e3, r.reason);
}

std::string reply_line(const RequestReplyMsg& r) {
  if (!r.accepted) return fmt::format("req {} REJECTED: {}", r.request_id, r.reason);
  std::string line = fmt::format("req {} ok T{}", r.request_id, r.task_id);
  if (r.robot_id >= 0) line += fmt::format(" -> r{}", r.robot_id);
  line += fmt::format(" plan {} @{}", r.plan_id, r.step);
  if (!r.reason.empty()) line += ": " + r.reason;
  return line;
}

/// The plan changes, oldest first: re-plans by plan id, then the request replies.
std::vector<std::string> change_lines(const Tables& tables) {
  std::vector<std::string> out;
  for (const ReplanMsg& r : tables.replans) out.push_back(replan_line(r));
  for (const RequestReplyMsg& r : tables.replies) out.push_back(reply_line(r));
  return out;
}

std::string poi_line(const PoiRow& p) {
  std::string est = p.estimate ? fmt::format("({:7.2f},{:7.2f})", p.estimate->x(), p.estimate->y())
                               : std::string("(      -,      -)");
  std::string truth =
      p.truth ? fmt::format("({:7.2f},{:7.2f})", p.truth->x(), p.truth->y()) : std::string("-");
  return fmt::format("tag {:<4} est {} obs {:<5} truth {} err {}", p.tag_id, est, p.observations,
                     truth, number_or_dash(p.error_m, 5, 2));
}

/// "busy 612  idle 200  waiting 30  done 150  lost 8" (states in this order, absent ones
/// left out) and the counts by type.
std::string fleet_state_line(const std::vector<RobotRow>& robots) {
  std::string line;
  for (const char* state : {"busy", "waiting", "idle", "done", "lost"}) {
    const auto n = std::count_if(robots.begin(), robots.end(),
                                 [&](const RobotRow& r) { return r.status == state; });
    if (n > 0) line += fmt::format("{}{} {}", line.empty() ? "" : "  ", state, n);
  }
  return line;
}

std::string fleet_line(const std::vector<RobotRow>& robots, double steps_per_s) {
  std::map<std::string, int> by_type;
  for (const RobotRow& r : robots) ++by_type[r.type.empty() ? "?" : r.type];
  std::string types;
  for (const auto& [type, n] : by_type)
    types += fmt::format("{}{} {}", types.empty() ? "" : ", ", type, n);
  std::string line = fmt::format("FLEET {} robots ({})", robots.size(), types);
  if (std::isfinite(steps_per_s)) line += fmt::format(" | {:.1f} steps/s", steps_per_s);
  return line;
}

/// "TASKS 4000: done 824 actv 12 trav 990 asgn 2174" (short states, in life-cycle order).
std::string task_count_line(const std::vector<TaskRow>& tasks) {
  std::map<std::string, int> by_state;
  for (const TaskRow& t : tasks) ++by_state[t.state];
  std::string line = fmt::format("TASKS {}:", tasks.size());
  for (const char* state : {"done", "active", "waiting", "travelling", "assigned", "unassigned",
                            "failed", "cancelled"}) {
    const auto it = by_state.find(state);
    if (it != by_state.end()) line += fmt::format(" {} {}", short_state(state), it->second);
  }
  return line;
}

}  // namespace

std::vector<RobotRow> top_robot_rows(const std::vector<RobotRow>& robots, std::size_t n) {
  std::vector<RobotRow> out(robots);
  const auto left_m = [](const RobotRow& r) {
    return r.planned_usage_m ? *r.planned_usage_m - r.usage_m : 0.0;
  };
  const auto before = [&](const RobotRow& a, const RobotRow& b) {
    if (a.lost != b.lost) return a.lost;
    if (a.lost) return a.id < b.id;
    const int ta = a.tasks_total - a.tasks_done, tb = b.tasks_total - b.tasks_done;
    if (ta != tb) return ta > tb;
    if (left_m(a) != left_m(b)) return left_m(a) > left_m(b);
    return a.id < b.id;
  };
  n = std::min(n, out.size());
  std::partial_sort(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n), out.end(), before);
  out.resize(n);
  return out;
}

std::string short_state(const std::string& state) {
  if (state == "unassigned") return "unas";
  if (state == "assigned") return "asgn";
  if (state == "travelling") return "trav";
  if (state == "waiting") return "wait";
  if (state == "active") return "actv";
  if (state == "done") return "done";
  if (state == "failed") return "FAIL";
  if (state == "cancelled") return "CNCL";
  return fmt::format("{:<4}", state.substr(0, 4));
}

std::vector<std::string> render_screen(const Tables& tables, const ScreenSize& size,
                                       double steps_per_s) {
  const int width = std::max(size.width, 40);
  const int height = std::max(size.height, 8);
  std::vector<std::string> lines;
  lines.push_back(header_line(tables.mission));
  lines.push_back(progress_line(tables.mission));

  // Budget: robots first, then tasks, then plan changes, then POIs (each section has a
  // header line).
  const int poi_lines = tables.pois.empty() ? 0 : 1 + std::min<int>(3, tables.pois.size());
  const std::vector<std::string> changes = change_lines(tables);
  const int change_lines_max = changes.empty() ? 0 : 1 + std::min<int>(4, changes.size());
  const int reserved = poi_lines + change_lines_max;
  int left = height - static_cast<int>(lines.size());
  const int budget = std::max(1, left - 2 - reserved - 2);
  const std::string robot_header =
      "ROBOT TYPE           X       Y  YAW TASK  USAGE / PLAN (m)  DONE    STATE";
  if (static_cast<int>(tables.robots.size()) <= budget) {
    lines.push_back(robot_header);
    for (const RobotRow& r : tables.robots) lines.push_back(robot_line(r));
  } else {
    // A fleet too large for the screen: its summary, then the robots that need attention
    // (lost first, then the most tasks left).
    lines.push_back(fleet_line(tables.robots, steps_per_s));
    lines.push_back(fleet_state_line(tables.robots));
    const int rows = std::max(1, budget - 3);  // as many lines as the rows of a small fleet
    lines.push_back(fmt::format("TOP {} OF {} ROBOTS (lost first, then most tasks left)", rows,
                                tables.robots.size()));
    lines.push_back(robot_header);
    for (const RobotRow& r : top_robot_rows(tables.robots, static_cast<std::size_t>(rows)))
      lines.push_back(robot_line(r));
  }

  left = height - static_cast<int>(lines.size()) - reserved;
  if (left >= 2 && !tables.tasks.empty()) {
    // A cell is 18 characters and its marker; cells are one blank apart: 20 n - 1 columns.
    const int per_line = std::max(1, (width + 1) / 20);
    const int task_lines = (static_cast<int>(tables.tasks.size()) + per_line - 1) / per_line;
    const int shown_lines = std::min(task_lines, left - 1);
    const bool marked = std::any_of(tables.tasks.begin(), tables.tasks.end(),
                                    [](const TaskRow& t) { return task_marker(t) != ' '; });
    if (shown_lines < task_lines) {
      // Too many to list: the counts by state lead, then the first tasks by id.
      lines.push_back(task_count_line(tables.tasks));
    } else {
      lines.push_back(marked
                          ? "TASKS (id robot state step; + added, > re-assigned, ! unallocatable)"
                          : "TASKS (id robot state step: start if active, finish if done)");
    }
    for (int l = 0; l < shown_lines; ++l) {
      std::string line;
      for (int c = 0; c < per_line; ++c) {
        const std::size_t i = static_cast<std::size_t>(l * per_line + c);
        if (i >= tables.tasks.size()) break;
        if (c > 0) line += ' ';
        line += task_cell(tables.tasks[i]);
        line += task_marker(tables.tasks[i]);  // in the first of the two separating blanks
      }
      if (!line.empty() && line.back() == ' ') line.pop_back();
      lines.push_back(line);
    }
    if (shown_lines < task_lines) {
      const int shown = (shown_lines - 1) * per_line;
      lines.back() = fmt::format("+{} more tasks", tables.tasks.size() - shown);
    }
  }

  left = height - static_cast<int>(lines.size()) - poi_lines;
  if (!changes.empty() && left >= 2) {
    const MissionRow& m = tables.mission;
    const int rows = std::min<int>(changes.size(), left - 1);
    std::string header = fmt::format(
        "PLAN CHANGES: {} re-plans, {} moved, {} added, {} cancelled, {} unalloc", m.replans,
        m.tasks_reassigned, m.tasks_added, m.tasks_cancelled, m.tasks_unallocatable);
    if (rows < static_cast<int>(changes.size())) {
      header += fmt::format(" (+{} older)", changes.size() - rows);
    }
    lines.push_back(header);
    for (std::size_t i = changes.size() - rows; i < changes.size(); ++i)
      lines.push_back(changes[i]);
  }

  left = height - static_cast<int>(lines.size());
  if (poi_lines > 0 && left >= 2) {
    lines.push_back("POIS (fused estimate vs ground truth, m)");
    const int rows = std::min<int>(tables.pois.size(), left - 1);
    for (int i = 0; i < rows; ++i) lines.push_back(poi_line(tables.pois[i]));
    if (rows < static_cast<int>(tables.pois.size())) {
      lines.back() = fmt::format("+{} more tags", tables.pois.size() - rows + 1);
    }
  }
  for (auto& line : lines) line = fit(line, width);
  if (static_cast<int>(lines.size()) > height) lines.resize(static_cast<std::size_t>(height));
  return lines;
}

std::string ansi_frame(const std::vector<std::string>& lines) {
  std::string out = "\x1b[H";
  for (const auto& line : lines) out += line + "\x1b[K\n";
  out += "\x1b[J";
  return out;
}

std::string plain_summary(const Tables& tables) {
  const MissionRow& m = tables.mission;
  std::string out =
      fmt::format("step {} t={:.1f}s {} tasks {}/{} est {:.1f}s", std::max<long long>(0, m.step),
                  m.time_s, m.state, m.tasks_done, m.tasks_total, m.makespan_estimate_s);
  if (tables.robots.size() > kPlainRobotsMax) {
    return out +
           fmt::format(" | {} robots: {}", tables.robots.size(), fleet_state_line(tables.robots));
  }
  for (const RobotRow& r : tables.robots) {
    const std::string task = r.current_task >= 0 ? fmt::format("T{}", r.current_task) : "-";
    out +=
        fmt::format(" | r{} {} {:.2f}/{} m {}", r.id, task, r.usage_m,
                    r.planned_usage_m ? fmt::format("{:.2f}", *r.planned_usage_m) : "-", r.status);
  }
  return out;
}

}  // namespace tcf::dash
