#pragma once
// The dashboard's terminal view: the tables laid out to fit a width x height screen
// (80 x 24 by default), redrawn in place with ANSI escapes when stdout is a terminal, and
// plain one-line summaries for logs (--plain, or when stdout is not a terminal).
#include <cmath>
#include <string>
#include <vector>

#include "dashboard/state/tables.hpp"

namespace tcf::dash {

struct ScreenSize {
  int width = 80;   ///< columns, >= 40
  int height = 24;  ///< rows, >= 8
};

/// The screen as lines: never more than size.height lines, none longer than size.width.
/// Mission header, one row per robot (a fleet with more robots than fit: a summary of
/// counts by type and state with `steps_per_s` when finite, then the top rows of
/// top_robot_rows that fit), tasks in compact cells (each followed by a marker:
/// '+' added after the first plan, '>' re-assigned, '!' unallocatable), the plan changes
/// (re-plans, then request replies; the newest that fit), POIs; sections that do not fit
/// end with a "+N more" line.
std::vector<std::string> render_screen(const Tables& tables, const ScreenSize& size = {},
                                       double steps_per_s = NAN);

/// The `n` robots a large fleet shows: lost ones first (by id), then the most tasks left, then the
/// most planned distance left, then by id.
std::vector<RobotRow> top_robot_rows(const std::vector<RobotRow>& robots, std::size_t n);

/// Above this many robots the plain summary gives counts by state instead of every robot.
inline constexpr std::size_t kPlainRobotsMax = 20;

/// ANSI frame that redraws `lines` in place: cursor home, each line cleared to its end,
/// everything below cleared.
std::string ansi_frame(const std::vector<std::string>& lines);

/// One line for logs: step, time, progress, and per robot its task, usage / plan, status
/// (more than kPlainRobotsMax robots: their count by state).
std::string plain_summary(const Tables& tables);

/// Four-letter task state for the compact task cells ("unas", "asgn", "trav", "wait",
/// "actv", "done", "FAIL").
std::string short_state(const std::string& state);

}  // namespace tcf::dash
