#pragma once
// The scenario model: robots, tasks, POIs and the tables they refer to (thesis eq. 3.1-3.4,
// Tables A.2, A.9, 4.1). Read from YAML and validated once at the edge (scenario_io.hpp);
// everything downstream receives only valid data.
#include <Eigen/Core>
#include <array>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/scenario/environment.hpp"
#include "common/scenario/sensing.hpp"

namespace tcf {

/// Robot types of the thesis: alpha, delta, rho fly; beta, epsilon, tau drive.
enum class RobotType { kAlpha, kDelta, kRho, kBeta, kEpsilon, kTau };
inline constexpr int kRobotTypeCount = 6;

/// Task types (Table 6.1, Table A.9): A1/A2 go-to-goal for ground/aerial robots,
/// B stationary observation, C raster search, D ground patrol, E delivery, F activation.
enum class TaskType { kA1, kA2, kB, kC, kD, kE, kF };
inline constexpr int kTaskTypeCount = 7;

const char* to_string(RobotType type);
const char* to_string(TaskType type);
std::optional<RobotType> robot_type_from_string(const std::string& name);
std::optional<TaskType> task_type_from_string(const std::string& name);
bool is_aerial(RobotType type);

/// Pinhole camera fixed to a robot body (thesis 4.3.1, A.24-A.26).
struct CameraConfig {
  int width_px = 640;                     ///< image width, > 0
  int height_px = 480;                    ///< image height, > 0
  double focal_px = 500.0;                ///< focal length f in pixels, > 0
  double cx_px = 320.0;                   ///< principal point C_x, pixels
  double cy_px = 240.0;                   ///< principal point C_y, pixels
  std::array<double, 6> body_to_link{};   ///< ^rS_CL [x y z roll pitch yaw] (m, rad), eq. A.24
  std::array<double, 6> link_to_image{};  ///< ^CLS_CI [x y z roll pitch yaw] (m, rad), eq. A.25
  int period_steps = 1;                   ///< a frame every this many sim steps, >= 1
  /// Brown-Conrady [k1, k2, p1, p2] of the lens (OpenCV's convention), all 0: a pinhole.
  /// Set from the scenario's sensing model (SensingModel::lens).
  std::array<double, 4> distortion{};
};

/// Constant parameters of one robot type (Table A.2).
struct RobotTypeParams {
  double radius_m = 0.3;               ///< inflated radius the planner keeps clear, > 0
  double body_radius_m = 0.16;         ///< physical radius used to judge collisions, (0, radius_m]
  double max_speed_mps = 0.26;         ///< V_max, > 0
  double max_yaw_rate_radps = 1.82;    ///< omega_max, > 0
  double cruise_height_m = 0.0;        ///< default flight height of go-to-goal tasks (aerial), >= 0
  std::optional<CameraConfig> camera;  ///< downward camera, UAVs only
};

/// Suitability s_ij per robot type and task type (Table A.9), values in [0, 1].
using SuitabilityTable = std::array<std::array<double, kTaskTypeCount>, kRobotTypeCount>;

struct Robot {
  int id = 0;  ///< unique, >= 0
  RobotType type = RobotType::kBeta;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  ///< start position (m); z = 0 if omitted
  double start_yaw_rad = 0.0;
  double capacity = std::numeric_limits<double>::infinity();  ///< u_i,max (m), eq. 3.14
};

/// Geometric task parameters of Table 4.1; which ones apply depends on the task type.
struct TaskGeometry {
  std::optional<double> height_m;     ///< B, C: observation / search height h
  std::optional<double> width_m;      ///< B: observation width w_c
  std::optional<double> side_m;       ///< C, D: side length L
  std::optional<double> heading_rad;  ///< B: viewing direction phi_d (default eq. 4.30)
  std::optional<double> swath_m;      ///< C: scan width w_s (eq. 4.31), overrides k * w_c

  friend bool operator==(const TaskGeometry&, const TaskGeometry&) = default;
};

struct Task {
  int id = 0;  ///< unique, >= 0
  TaskType type = TaskType::kE;
  Eigen::Vector3d location = Eigen::Vector3d::Zero();  ///< (x_j, y_j[, z_j]) (m)
  double cost = 0.0;                                   ///< actuation cost c_j (m), eq. 3.8
  std::vector<int> prerequisites;  ///< task ids that must be done first, eq. 3.16
  TaskGeometry geometry;
  /// Only these robot ids may take the task (empty: any suitable robot). Used by the
  /// thesis's TSPLIB encoding for per-robot return-to-depot tasks.
  std::vector<int> only_robots;

  friend bool operator==(const Task&, const Task&) = default;
};

/// An AprilTag-marked point of interest (issue: aerial observation).
struct Poi {
  int id = 0;
  int tag_id = 0;  ///< tag36h11 code id
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double size_m = 0.5;  ///< tag side length (black border), > 0
  double yaw_rad = 0.0;
};

/// A request scripted in the scenario, applied at an exact lockstep step (reproducible).
struct ScenarioEvent {
  enum class Kind { kAdd, kCancel, kFail };
  long long step = 0;  ///< lockstep step >= 0 at which it applies
  Kind kind = Kind::kAdd;
  Task task;          ///< kAdd: the task to add, read and validated like a tasks: entry
  int task_id = -1;   ///< kCancel: id of the task to cancel
  int robot_id = -1;  ///< kFail: id of the robot to treat as lost
};

/// poi_tasks: every POI the UAVs localise becomes a task made from this template.
struct PoiTaskRule {
  TaskType type = TaskType::kF;
  int min_observations = 3;  ///< fused observations of a tag before its task is made, >= 1
  TaskGeometry geometry;     ///< extra task fields given in the block (height_m, side_m, ...)
  /// c_j of a made task, m: as the tasks: reader computes it for that type/geometry unless
  /// `cost:` is given.
  double cost = 0.0;
  /// A not-started task moves when its tag's estimate moves more than this, m, > 0.
  double relocate_m = 0.1;
  /// The task made from tag t has id first_task_id + t; default: the smallest multiple of
  /// 1000 strictly greater than every task id of the scenario and its add events.
  int first_task_id = 1000;
};

struct Scenario {
  std::string name;
  std::string source_path;        ///< file it was read from (for messages)
  double min_suitability = 0.65;  ///< s_min (Table A.1), in [0, 1]
  SuitabilityTable suitability{};
  std::array<RobotTypeParams, kRobotTypeCount> robot_types{};
  std::vector<Robot> robots;
  std::vector<Task> tasks;
  std::vector<Poi> pois;
  bool return_to_start = false;  ///< routes end at each robot's start (mTSP)
  /// `mission: {time_limit_s: T}`: the mission ends T s of simulated time after its start,
  /// done or not, and a run-time request no robot can finish by then is rejected. None:
  /// no limit.
  std::optional<double> time_limit_s;
  std::vector<ScenarioEvent> events;     ///< sorted by step (stable), from `events:`
  std::optional<PoiTaskRule> poi_tasks;  ///< from `poi_tasks:`
  SensingModel sensing;                  ///< from `sensing:` (default model if absent)
  Environment environment;               ///< from `obstacles:` and `map:`
  /// Source line of each robots: / tasks: entry (empty when not read from YAML), for the
  /// messages of checks made after reading (validate_environment).
  std::vector<int> robot_lines;
  std::vector<int> task_lines;

  const RobotTypeParams& params(RobotType type) const {
    return robot_types[static_cast<int>(type)];
  }
  double suitability_of(RobotType robot, TaskType task) const {
    return suitability[static_cast<int>(robot)][static_cast<int>(task)];
  }
  /// Index into tasks of the task with this id, or -1.
  int task_index(int task_id) const;
  /// Index into robots of the robot with this id, or -1.
  int robot_index(int robot_id) const;
};

/// Parses ONE task written as YAML text (a flow map like an entry of tasks:, e.g.
/// "{id: 100, type: B, location: [3, 4], height_m: 2}") with exactly the code path the
/// scenario reader uses for a tasks: entry (same defaults, same cost computation, same
/// checks of types, numbers, geometry, only_robots against the scenario's robots, no
/// self-prerequisite). Throws tcf::InputError with a file-less message in the `key: reason`
/// form, e.g. "task.type: unknown task type 'Q'". It does not check the id or the
/// prerequisites against other tasks (the caller does). Defined in task_yaml.cpp.
Task parse_task_text(const std::string& yaml_text, const Scenario& scenario);

/// The inverse, one line of YAML flow map that parse_task_text reads back to an equal Task.
std::string task_to_yaml(const Task& task);

}  // namespace tcf
