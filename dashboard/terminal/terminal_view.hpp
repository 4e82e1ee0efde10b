#pragma once
// The dashboard's terminal view: the tables laid out to fit a width x height screen
// (80 x 24 by default), redrawn in place with ANSI escapes when stdout is a terminal, and
// plain one-line summaries for logs (--plain, or when stdout is not a terminal).
#include <string>
#include <vector>

#include "dashboard/state/tables.hpp"

namespace tcf::dash {

struct ScreenSize {
  int width = 80;   ///< columns, >= 40
  int height = 24;  ///< rows, >= 8
};

/// The screen as lines: never more than size.height lines, none longer than size.width.
/// Mission header, one row per robot, tasks in compact cells (each followed by a marker:
/// '+' added after the first plan, '>' re-assigned, '!' unallocatable), the plan changes
/// (re-plans, then request replies; the newest that fit), POIs; sections that do not fit
/// end with a "+N more" line.
std::vector<std::string> render_screen(const Tables& tables, const ScreenSize& size = {});

/// ANSI frame that redraws `lines` in place: cursor home, each line cleared to its end,
/// everything below cleared.
std::string ansi_frame(const std::vector<std::string>& lines);

/// One line for logs: step, time, progress, and per robot its task, usage / plan, status.
std::string plain_summary(const Tables& tables);

/// Four-letter task state for the compact task cells ("unas", "asgn", "trav", "wait",
/// "actv", "done", "FAIL").
std::string short_state(const std::string& state);

}  // namespace tcf::dash
