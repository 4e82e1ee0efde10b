#pragma once
// Drives the views from the state at a throttled rate: the terminal screen (ANSI, redrawn
// in place) or plain log lines, and the web view's frames (Server-Sent Events): deltas while
// the state changes, a full frame after a structure change and once it is quiet.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "dashboard/state/dashboard_state.hpp"
#include "dashboard/state/web_frames.hpp"
#include "dashboard/terminal/terminal_map.hpp"
#include "dashboard/terminal/terminal_view.hpp"
#include "dashboard/web/web_server.hpp"

namespace tcf::dash {

enum class TerminalMode { kScreen, kPlain, kNone };

struct ViewOptions {
  TerminalMode terminal = TerminalMode::kScreen;
  double refresh_hz = 10.0;     ///< at most this many screen / web updates per second, > 0
  double plain_period_s = 5.0;  ///< plain mode: a summary line at most this often, > 0
  ScreenSize screen;            ///< screen mode: the size when the terminal does not tell its own
};

/// Extra facts a replay adds to the web snapshot ({"replay": {...}}).
struct ReplayProgress {
  std::size_t delivered = 0;
  std::size_t total = 0;
  bool done = false;
};

class ViewDriver {
 public:
  using Clock = std::chrono::steady_clock;

  /// `web` may be null (no --http). Output goes to `out` (stdout).
  ViewDriver(const ViewOptions& options, WebServer* web, std::FILE* out);

  /// Notes from DashboardState::apply: printed at once in plain mode.
  void note(const DashboardState& state, const std::string& text);
  /// Redraws whatever is due; `force` redraws now (final frame).
  void update(const DashboardState& state, const std::optional<ReplayProgress>& replay,
              bool force = false);

 private:
  /// The terminal's rows and columns (TIOCGWINSZ), else options_.screen.
  ScreenSize screen_size() const;
  /// Sim steps per wall second, from the truth steps seen; NaN until a second has passed.
  double steps_per_s(const DashboardState& state, Clock::time_point now);

  ViewOptions options_;
  WebServer* web_;
  std::FILE* out_;
  Clock::time_point last_screen_{};
  Clock::time_point last_web_{};
  Clock::time_point last_plain_{};
  long screen_version_ = -1;
  long web_version_ = -1;
  long plain_version_ = -1;
  bool replay_done_published_ = false;
  bool web_full_ = false;  // the last web frame was a full one
  WebFrames frames_;
  std::optional<std::pair<Clock::time_point, long long>> rate_sample_;
  double steps_per_s_ = NAN;
};

}  // namespace tcf::dash
