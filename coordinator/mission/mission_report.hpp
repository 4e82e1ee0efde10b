#pragma once
// The mission report (report.json), as thesis Tables 6.6-6.11 report a run: per robot its
// sequence, planned and actual usage u_i and tasks done; per task its robot, state and
// start / finish steps; the system's total cost C and objective F planned vs actual,
// makespan, separation, lost robots; the UAVs' raw POI detections (`poi_detections`) and
// their estimates fused into one map (`pois`), evaluated against the ground truth when it
// is known (`poi_evaluation`).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/scenario/scenario.hpp"
#include "coordinator/allocation/allocator.hpp"
#include "coordinator/mission/mission_tracker.hpp"
#include "coordinator/mission/online_mission.hpp"
#include "coordinator/mission/process_restarts.hpp"
#include "coordinator/mission/system_monitor.hpp"

namespace tcf::mission {

/// Everything the report is made of.
struct ReportInputs {
  const Scenario* scenario = nullptr;
  const alloc::AllocationResult* allocation = nullptr;
  const MissionTracker* tracker = nullptr;
  const OnlineMission* online = nullptr;  ///< re-plans and requests (may be null)
  /// When each request was written, taken and answered (may be null).
  const std::map<std::string, RequestTiming>* request_timings = nullptr;
  int coordinator_restarts = 0;
  /// Every process's restarts (`restarts`); its coordinator count is coordinator_restarts.
  ProcessRestarts restarts;
  const TruthView* truth = nullptr;                  ///< the sim's last snapshot; null if none came
  const std::map<int, RobotView>* robots = nullptr;  ///< latest fleet/state per robot
  std::vector<int> lost_robots;                      ///< ascending
  std::uint64_t seed = 0;
  alloc::ConstraintSwitches constraints;  ///< which constraints the allocation honoured
  double wall_time_s = 0.0;               ///< sequences published -> mission ended
  double announce_wall_s = 0.0;           ///< coordinator start -> every robot announced
  std::string end_reason;
  std::vector<perception::PoiEstimate> poi_estimates;  ///< every robot's, all tags
  /// Every raw detection (robot_id, step, tag_id, position_m); reported by step, then robot.
  std::vector<perception::RawObservation> poi_detections;
  std::vector<Poi> ground_truth_pois;     ///< to evaluate the fused map against (may be empty)
  const alloc::LegModel* legs = nullptr;  ///< planned paths between tasks (obstacles), or null
};

nlohmann::json make_report(const ReportInputs& in);

/// Writes `report` to `path` (pretty, one key per line) via a temporary file and rename,
/// so a reader never sees half a report. Throws InputError naming the path on failure.
void write_report(const nlohmann::json& report, const std::string& path);

}  // namespace tcf::mission
