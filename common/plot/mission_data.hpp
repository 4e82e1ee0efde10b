#pragma once
// What the mission and convergence plots read from disk: the coordinator's report.json
// (the keys the plots read: robots, tasks, pois, poi_detections, makespan_s, ...), the sim's
// trajectory.jsonl (one line per step: {"step", "t", "robots": [{"id", "x", "y", ...}]}), and
// allocation progress logs (JSON lines {"time_s", "objective"[, "allocated", "algorithm"]}). Every
// reader throws tcf::InputError "file[:line]: key: reason".
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tcf::plot {

struct ReportRobot {
  int id = 0;
  std::string type;
  std::vector<int> sequence;
  double planned_usage_m = 0.0;
  double actual_usage_m = 0.0;
  int tasks_done = 0;
  bool lost = false;
};

struct ReportTask {
  int id = 0;
  int robot = -1;
  std::string state;
  long long start_step = -1;
  long long finish_step = -1;
};

/// A filtered POI estimate of the report's `pois` list.
struct ReportPoi {
  int tag_id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  int observations = 0;
};

/// A raw POI detection of the report's `poi_detections` list (one tag seen in one frame).
struct ReportDetection {
  int robot = -1;                                      ///< robot whose camera saw the tag
  long long step = 0;                                  ///< step of the frame
  int tag_id = 0;                                      ///< decoded tag id
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< raw estimate, m (RF_G)
};

struct MissionReport {
  std::string scenario;
  std::string scenario_file;  ///< "scenario_file" if the report names one (resolved), else ""
  std::string algorithm;
  bool completed = false;
  long long steps = 0;
  double makespan_s = 0.0;
  double min_separation_m = 0.0;
  std::vector<int> lost_robots;
  std::vector<ReportRobot> robots;
  std::vector<ReportTask> tasks;
  std::vector<ReportPoi> pois;
  std::vector<ReportDetection> poi_detections;  ///< empty when the report has none
};

MissionReport read_mission_report(const std::string& path);

/// Planar trajectory per robot id, keeping a point only when the robot moved at least
/// `min_spacing_m` since the last kept one (and always the first and last).
std::map<int, std::vector<Eigen::Vector2d>> read_trajectory(const std::string& path,
                                                            double min_spacing_m = 0.01);

/// One allocation run's best objective over time.
struct ProgressSeries {
  std::string label;  ///< "algorithm" of the first line, else the file name without .jsonl
  std::vector<double> time_s;
  std::vector<double> objective;
};

ProgressSeries read_progress(const std::string& path);

/// One line of a progress log as read_progress reads it (no newline): {"algorithm",
/// "time_s", "objective"[, "allocated"]}; allocated < 0 leaves it out. Every writer of the
/// logs (tcf allocate --progress, tcf bench-tsplib, convergence_bench) uses this one.
std::string progress_line(const std::string& algorithm, double time_s, double objective,
                          int allocated = -1);

}  // namespace tcf::plot
