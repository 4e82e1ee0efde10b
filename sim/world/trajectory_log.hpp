#pragma once
// The sim's trajectory log, one JSON object per line and step (trajectory.jsonl):
//   {"step":k,"t":k*dt,"robots":[{"id","x","y","z","yaw","vx","vy","vz","wz","task",
//    "phase","lost","done":[task ids this robot reported done at step k]}...]}
// and a last line {"step":K,"t":..,"end":"<reason>","robots":[...]}. Numbers are printed
// in shortest round-trip form, so equal runs give byte-identical files.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "sim/world/world.hpp"

namespace tcf::sim {

/// What an agent reported with its command for a step.
struct AgentReport {
  int task_id = -1;            ///< current task, -1 when none
  const char* phase = "idle";  ///< "idle", "travelling", "waiting" or "active"
  std::vector<int> done_now;   ///< tasks it reported done at this step
};

class TrajectoryLog {
 public:
  /// Creates (truncates) the file; throws tcf::InputError naming it if that fails.
  explicit TrajectoryLog(const std::filesystem::path& path);
  /// Resumes the file a killed sim wrote: keeps its first `resume_bytes` bytes (the steps
  /// before the checkpoint) and appends after them. Throws InputError naming the file when
  /// it is shorter than that or cannot be opened.
  TrajectoryLog(const std::filesystem::path& path, std::uint64_t resume_bytes);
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
  std::uint64_t bytes() const { return bytes_; }

 private:
  void write_robots(std::string& line, const World& world, std::span<const AgentReport> reports);
  std::FILE* file_ = nullptr;
  std::uint64_t bytes_ = 0;
};

}  // namespace tcf::sim
