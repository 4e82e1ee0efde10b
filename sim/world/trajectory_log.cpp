#include "sim/world/trajectory_log.hpp"

#include <fmt/format.h>

#include "common/core/error.hpp"

namespace tcf::sim {
namespace {
void fill(trajectory::StepRecord& record, const World& world,
          std::span<const AgentReport> reports) {
  record.step = world.step();
  record.t_s = world.time_s();
  record.end_reason.reset();
  const auto& bodies = world.bodies();
  record.robots.resize(bodies.size());
  const AgentReport empty;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Body& b = bodies[i];
    const auto& s = b.state;
    const AgentReport& report = i < reports.size() ? reports[i] : empty;
    trajectory::RobotRecord& r = record.robots[i];
    r.id = b.id;
    r.x_m = s.position_m.x();
    r.y_m = s.position_m.y();
    r.z_m = s.position_m.z();
    r.yaw_rad = s.yaw_rad;
    r.vx_mps = s.velocity_mps.x();
    r.vy_mps = s.velocity_mps.y();
    r.vz_mps = s.velocity_mps.z();
    r.wz_radps = s.yaw_rate_radps;
    r.task_id = report.task_id;
    r.phase = trajectory::phase_from_name(report.phase);
    r.lost = b.lost;
    r.done_now = report.done_now;
  }
}
}  // namespace

const char* trajectory_file_name(TrajectoryFormat format) {
  return format == TrajectoryFormat::kCompact ? "trajectory.tcft" : "trajectory.jsonl";
}

TrajectoryLog::TrajectoryLog(const std::filesystem::path& path, TrajectoryFormat format,
                             double dt_s) {
  if (format == TrajectoryFormat::kCompact) {
    compact_ = std::make_unique<trajectory::CompactTrajectoryWriter>(path, dt_s);
    return;
  }
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) throw InputError(path.string() + ": cannot create trajectory log");
}

TrajectoryLog::TrajectoryLog(const std::filesystem::path& path, TrajectoryFormat format,
                             double dt_s, std::uint64_t resume_bytes) {
  if (format == TrajectoryFormat::kCompact) {
    compact_ = std::make_unique<trajectory::CompactTrajectoryWriter>(path, dt_s, resume_bytes);
    return;
  }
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

void TrajectoryLog::write(const trajectory::StepRecord& step) {
  if (compact_) {
    compact_->write(step);
    return;
  }
  line_.clear();
  trajectory::append_json_line(line_, step);
  std::fwrite(line_.data(), 1, line_.size(), file_);
  bytes_ += line_.size();
}

void TrajectoryLog::write_step(const World& world, std::span<const AgentReport> reports) {
  fill(record_, world, reports);
  write(record_);
}

void TrajectoryLog::write_end(const World& world, std::span<const AgentReport> reports,
                              const std::string& reason) {
  fill(record_, world, reports);
  record_.end_reason = reason;
  write(record_);
  flush();
}

void TrajectoryLog::flush() {
  if (compact_) compact_->flush();
  if (file_ != nullptr) std::fflush(file_);
}

std::uint64_t TrajectoryLog::bytes() const { return compact_ ? compact_->bytes() : bytes_; }

}  // namespace tcf::sim
