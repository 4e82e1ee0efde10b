#include "dashboard/view_driver.hpp"

#include <fmt/format.h>
#include <sys/ioctl.h>

namespace tcf::dash {

ViewDriver::ViewDriver(const ViewOptions& options, WebServer* web, std::FILE* out)
    : options_(options), web_(web), out_(out) {
  if (options_.refresh_hz <= 0.0) options_.refresh_hz = 10.0;
  if (options_.plain_period_s <= 0.0) options_.plain_period_s = 5.0;
}

void ViewDriver::note(const DashboardState& state, const std::string& text) {
  if (options_.terminal != TerminalMode::kPlain) return;
  std::fprintf(out_, "[step %lld] %s\n", std::max(0LL, state.mission().step), text.c_str());
  std::fflush(out_);
}

ScreenSize ViewDriver::screen_size() const {
  // The terminal's size now (it may have been resized), else the configured one.
  winsize w{};
  if (::ioctl(::fileno(out_), TIOCGWINSZ, &w) == 0 && w.ws_row > 0 && w.ws_col > 0) {
    return {w.ws_col, w.ws_row};
  }
  return options_.screen;
}

double ViewDriver::steps_per_s(const DashboardState& state, Clock::time_point now) {
  // Over at least a second of wall time, so the figure does not flicker with each frame.
  const long long step = state.mission().step;
  if (!rate_sample_ || step < rate_sample_->second) {
    rate_sample_ = {now, step};
    return steps_per_s_;
  }
  const double elapsed_s = std::chrono::duration<double>(now - rate_sample_->first).count();
  if (elapsed_s >= 1.0) {
    steps_per_s_ = static_cast<double>(step - rate_sample_->second) / elapsed_s;
    rate_sample_ = {now, step};
  }
  return steps_per_s_;
}

void ViewDriver::update(const DashboardState& state, const std::optional<ReplayProgress>& replay,
                        bool force) {
  const auto now = Clock::now();
  const auto period = std::chrono::duration<double>(1.0 / options_.refresh_hz);
  const long version = state.version();

  const bool replay_finished_now = replay && replay->done && !replay_done_published_;
  const bool due = force || replay_finished_now || now - last_web_ >= period;
  // Once the state is quiet, one full frame so /api/state (the latest full frame) catches up.
  const bool catch_up = version == web_version_ && !web_full_ && now - last_web_ >= period;
  if (web_ != nullptr && due && (version != web_version_ || replay_finished_now || catch_up)) {
    WebFrame frame = (force || catch_up) ? frames_.full(state) : frames_.next(state);
    if (replay) {
      // Spliced into the frame's object: the frame is built once, without the replay.
      const nlohmann::json progress = {
          {"delivered", replay->delivered}, {"total", replay->total}, {"done", replay->done}};
      frame.json.insert(frame.json.size() - 1, ",\"replay\":" + progress.dump());
      replay_done_published_ = replay->done;
    }
    web_->publish(std::move(frame.json), frame.full);
    web_version_ = version;
    web_full_ = frame.full;
    last_web_ = now;
  }

  if (options_.terminal == TerminalMode::kScreen && version != screen_version_ &&
      (force || now - last_screen_ >= period)) {
    const std::string frame = ansi_frame(
        render_screen_with_map(state, make_tables(state), screen_size(), steps_per_s(state, now)));
    std::fwrite(frame.data(), 1, frame.size(), out_);
    std::fflush(out_);
    screen_version_ = version;
    last_screen_ = now;
  }

  const auto plain_period = std::chrono::duration<double>(options_.plain_period_s);
  if (options_.terminal == TerminalMode::kPlain && version != plain_version_ &&
      (force || now - last_plain_ >= plain_period)) {
    std::fprintf(out_, "%s\n", plain_summary(make_tables(state)).c_str());
    std::fflush(out_);
    plain_version_ = version;
    last_plain_ = now;
  }
}

}  // namespace tcf::dash
