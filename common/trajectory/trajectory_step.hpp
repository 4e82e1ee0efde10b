#pragma once
// One step of the sim's trajectory log, and its line of trajectory.jsonl:
//   {"step":k,"t":k*dt,"robots":[{"id","x","y","z","yaw","vx","vy","vz","wz","task",
//    "phase","lost","done":[task ids this robot reported done at step k]}...]}
// and a last line {"step":K,"t":..,"end":"<reason>","robots":[...]}. Numbers are printed
// in shortest round-trip form, so equal runs give byte-identical lines, and a step decoded
// from the compact form (trajectory_codec.hpp) prints the very bytes the sim wrote.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tcf::trajectory {

/// What a robot's agent reported for the step; the order of the names is their code in the
/// compact form.
enum class Phase : std::uint8_t { kIdle, kTravelling, kWaiting, kActive };
const char* phase_name(Phase phase);
/// The phase named `name`; throws tcf::InputError for another name.
Phase phase_from_name(std::string_view name);

struct RobotRecord {
  int id = 0;
  double x_m = 0, y_m = 0, z_m = 0, yaw_rad = 0;            ///< pose in the world frame
  double vx_mps = 0, vy_mps = 0, vz_mps = 0, wz_radps = 0;  ///< velocity over the last step
  int task_id = -1;                                         ///< current task, -1 when none
  Phase phase = Phase::kIdle;
  bool lost = false;
  std::vector<int> done_now;  ///< tasks it reported done at this step
};

struct StepRecord {
  std::int64_t step = 0;
  double t_s = 0;
  std::optional<std::string> end_reason;  ///< set on the last line only
  std::vector<RobotRecord> robots;        ///< in the sim's body order
};

/// Appends the step's JSON line, newline included.
void append_json_line(std::string& line, const StepRecord& step);

}  // namespace tcf::trajectory
