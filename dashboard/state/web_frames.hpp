#pragma once
// The frames the web page is sent (small enough for 1000 robots). A full frame holds everything the
// page draws, robots and tasks as arrays of rows (the field names once, in *_fields); a
// delta frame holds only the rows that changed since the previous frame, the new trail
// points and the mission row, and costs time and bytes in proportion to the changes.
//
// Full: {"version", "full": true, "mission", "robot_fields", "robots", "robot_info_fields",
//        "robot_info", "trails", "max_trail_points", "task_fields", "tasks", "task_paths",
//        "routes", "paths", "pois", "replans", "replies"}
// Delta: {"version", "full": false, "base" (the version it follows), "mission", and only
//        when non-empty "robots", "robot_info", "trails", "paths", "tasks", "pois"}.
// A trail entry is [robot id, x0, y0, x1, y1, ...] (a delta's are appended; the page thins
// a trail past max_trail_points as the state does); task_paths [task id, x0, y0, ...];
// routes [robot id, x0, y0, ...]; paths [robot id, x0, y0, ...] each robot's global path
// (fleet/path: where it planned from, the corners, the goal; a delta's replace the robot's,
// [robot id] alone clears it). The static environment is not in the frames: the page gets
// it once from /api/environment (environment_json.hpp). Positions in m to 0.01 m, yaw in rad to 0.01.
#include <nlohmann/json.hpp>
#include <string>
#include <unordered_map>

#include "dashboard/state/dashboard_state.hpp"
#include "dashboard/state/tables.hpp"

namespace tcf::dash {

struct WebFrame {
  std::string json;  ///< the frame, serialised
  bool full = false;
  long version = 0;  ///< state version it shows
};

struct WebFrameOptions {
  /// A full frame thins every trail evenly so that all of them together hold at most this
  /// many points (at least 16 a robot): 1000 robots x 600 points would be 8 MB of JSON.
  int max_trail_points_total = 40000;
};

class WebFrames {
 public:
  explicit WebFrames(const WebFrameOptions& options = {});

  /// Everything the page draws, as of now.
  WebFrame full(const DashboardState& state);
  /// What changed since the previous frame. A full frame instead when there was none, when
  /// the structure changed (a robot added, a sequence, a re-plan, a reply, the scenario),
  /// or when the deltas since the last full frame outweigh it (so a page that joins late
  /// replays at most twice a full frame, and full frames cost O(changes) amortised).
  WebFrame next(const DashboardState& state);

  /// Version of the last frame built, -1 before one.
  long version() const { return version_; }

 private:
  nlohmann::json robot_rows_json(const DashboardState& state, const std::vector<int>& ids);
  void count_task(const TaskRow& row, int sign);

  WebFrameOptions options_;
  long version_ = -1;
  long poi_version_ = -1;
  std::size_t full_bytes_ = 0;
  std::size_t delta_bytes_ = 0;  // since the last full frame
  TaskTally tally_;
  std::unordered_map<int, RobotTaskCount> counts_;  // robot id -> its tasks
  std::unordered_map<int, TaskRow> task_rows_;      // task id -> row last counted
  std::unordered_map<int, std::string> robot_sent_, task_sent_;  // rows as sent
  struct InfoSent {
    std::string type;
    double radius_m = -1.0, body_radius_m = -1.0;
  };
  std::unordered_map<int, InfoSent> info_sent_;
  std::unordered_map<int, std::size_t> trail_sent_;  // robot id -> trail size when sent
  std::unordered_map<int, int> trail_generation_;
  std::unordered_map<int, int> path_sent_;  // robot id -> path generation sent
  std::unordered_map<int, std::string> colour_;  // robot id -> colour (by id order)
};

}  // namespace tcf::dash
