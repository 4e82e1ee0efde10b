#pragma once
// The sim's trajectory log: one record per step (common/trajectory/trajectory_step.hpp),
// as JSON lines (trajectory.jsonl, the reference text) or in the compact form
// (trajectory.tcft, common/trajectory/compact_trajectory_file.hpp) that `tcf trajectory cat`
// expands to the same bytes. A resumed sim (sim --resume) keeps the bytes its checkpoint
// counted and appends after them.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "common/trajectory/compact_trajectory_file.hpp"
#include "sim/world/world.hpp"

namespace tcf::sim {

/// What an agent reported with its command for a step.
struct AgentReport {
  int task_id = -1;            ///< current task, -1 when none
  const char* phase = "idle";  ///< "idle", "travelling", "waiting" or "active"
  std::vector<int> done_now;   ///< tasks it reported done at this step
};

enum class TrajectoryFormat { kJsonLines, kCompact };

/// The file name of the log in its format: trajectory.jsonl or trajectory.tcft.
const char* trajectory_file_name(TrajectoryFormat format);

class TrajectoryLog {
 public:
  /// Creates (truncates) the file; throws tcf::InputError naming it if that fails.
  explicit TrajectoryLog(const std::filesystem::path& path,
                         TrajectoryFormat format = TrajectoryFormat::kJsonLines, double dt_s = 0.1);
  /// Resumes the file a killed sim wrote: keeps its first `resume_bytes` bytes (the steps
  /// before the checkpoint) and appends after them. Throws InputError naming the file when
  /// it is shorter than that, no record ends there (compact) or it cannot be opened.
  TrajectoryLog(const std::filesystem::path& path, TrajectoryFormat format, double dt_s,
                std::uint64_t resume_bytes);
  ~TrajectoryLog();
  TrajectoryLog(const TrajectoryLog&) = delete;
  TrajectoryLog& operator=(const TrajectoryLog&) = delete;

  /// The snapshot of world.step() with the commands that answered it.
  void write_step(const World& world, std::span<const AgentReport> reports);
  /// The final snapshot (no commands answer it) and why the run ended.
  void write_end(const World& world, std::span<const AgentReport> reports,
                 const std::string& reason);
  /// Hands what was written to the kernel (it then outlives a killed process).
  void flush();
  /// Bytes written to the file so far (including those resumed).
  std::uint64_t bytes() const;

 private:
  void write(const trajectory::StepRecord& step);
  std::FILE* file_ = nullptr;  // JSON lines
  std::uint64_t bytes_ = 0;    // of the JSON lines
  std::unique_ptr<trajectory::CompactTrajectoryWriter> compact_;
  trajectory::StepRecord record_;  // reused: its robots' vectors keep their capacity
  std::string line_;
};

}  // namespace tcf::sim
