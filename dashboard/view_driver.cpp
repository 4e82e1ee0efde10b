#include "dashboard/view_driver.hpp"

#include <fmt/format.h>

#include "dashboard/state/state_json.hpp"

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

void ViewDriver::update(const DashboardState& state, const std::optional<ReplayProgress>& replay,
                        bool force) {
  const auto now = Clock::now();
  const auto period = std::chrono::duration<double>(1.0 / options_.refresh_hz);
  const long version = state.version();

  const bool replay_finished_now = replay && replay->done && !replay_done_published_;
  if (web_ != nullptr && (version != web_version_ || replay_finished_now) &&
      (force || replay_finished_now || now - last_web_ >= period)) {
    nlohmann::json snapshot = snapshot_json(state);
    if (replay) {
      snapshot["replay"] = {
          {"delivered", replay->delivered}, {"total", replay->total}, {"done", replay->done}};
      replay_done_published_ = replay->done;
    }
    web_->publish(snapshot.dump());
    web_version_ = version;
    last_web_ = now;
  }

  if (options_.terminal == TerminalMode::kScreen && version != screen_version_ &&
      (force || now - last_screen_ >= period)) {
    const std::string frame = ansi_frame(render_screen(make_tables(state), options_.screen));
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
