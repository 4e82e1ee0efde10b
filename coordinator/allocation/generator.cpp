// Synthetic scenario generator (see generator.hpp).
#include "coordinator/allocation/generator.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "common/core/error.hpp"
#include "common/scenario/config_tables.hpp"
#include "common/scenario/scenario_io.hpp"
#include "common/scenario/task_cost.hpp"

namespace tcf::alloc {
namespace {

constexpr RobotType kAerial[] = {RobotType::kAlpha, RobotType::kDelta, RobotType::kRho};
constexpr RobotType kGround[] = {RobotType::kBeta, RobotType::kEpsilon, RobotType::kTau};
constexpr TaskType kTaskTypes[] = {TaskType::kA1, TaskType::kA2, TaskType::kB, TaskType::kC,
                                   TaskType::kD,  TaskType::kE,  TaskType::kF};

double uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

// Geometry of Table 4.1 for a task type, drawn at random; its cost follows (Table 6.1).
TaskGeometry random_geometry(TaskType type, Rng& rng) {
  TaskGeometry g;
  switch (type) {
    case TaskType::kB:
      g.height_m = uniform(rng, 1.0, 3.0);
      g.width_m = uniform(rng, 1.0, 3.0);
      break;
    case TaskType::kC:
      g.height_m = 2.0;
      g.side_m = uniform(rng, 1.0, 4.0);
      g.swath_m = 0.8;
      break;
    case TaskType::kD:
      g.side_m = uniform(rng, 0.5, 2.0);
      break;
    default:
      break;
  }
  return g;
}

}  // namespace

std::optional<std::string> validate(const GeneratorParams& p) {
  if (p.tasks < 1 || p.tasks > 5000) return "tasks: must be in [1, 5000]";
  if (p.robots < 1 || p.robots > 500) return "robots: must be in [1, 500]";
  if (!(p.area_m > 0.0 && std::isfinite(p.area_m))) return "area_m: must be > 0";
  if (!(p.ground_share >= 0.0 && p.ground_share <= 1.0)) return "ground_share: must be in [0, 1]";
  if (!(p.clustered_share >= 0.0 && p.clustered_share <= 1.0)) {
    return "clustered_share: must be in [0, 1]";
  }
  if (!(p.chained_share >= 0.0 && p.chained_share <= 1.0)) {
    return "chained_share: must be in [0, 1]";
  }
  if (p.max_chain_length < 2) return "max_chain_length: must be >= 2";
  if (!(p.capacity_factor >= 0.0 && std::isfinite(p.capacity_factor))) {
    return "capacity_factor: must be >= 0";
  }
  return std::nullopt;
}

Scenario generate_scenario(const GeneratorParams& params, Rng& rng) {
  if (const auto error = validate(params)) throw InputError("generate: " + *error);
  Scenario s;
  s.name = params.name.empty()
               ? "gen-" + std::to_string(params.tasks) + "T-" + std::to_string(params.robots) + "R"
               : params.name;
  s.source_path = "generated:" + s.name;
  s.suitability = load_suitability((default_config_dir() / "suitability.yaml").string());
  s.robot_types = load_robot_types((default_config_dir() / "robot_types.yaml").string());
  s.return_to_start = params.return_to_start;
  const double side = params.area_m;

  // Robots: the first round(share * M) drive, the rest fly; types cycle within each kind.
  const int ground = static_cast<int>(std::lround(params.ground_share * params.robots));
  for (int i = 0; i < params.robots; ++i) {
    Robot r;
    r.id = i;
    r.type = i < ground ? kGround[i % 3] : kAerial[(i - ground) % 3];
    r.start = params.common_start
                  ? Eigen::Vector3d(side / 2, side / 2, 0.0)
                  : Eigen::Vector3d(uniform(rng, 0, side), uniform(rng, 0, side), 0);
    s.robots.push_back(r);
  }

  // Task types some robot of this fleet may take (Table A.9, s_min).
  std::vector<TaskType> types;
  for (TaskType t : kTaskTypes) {
    if (!params.mixed_types && t != TaskType::kA1 && t != TaskType::kA2) continue;
    bool takeable = true;
    if (!params.mixed_types) {
      for (const Robot& r : s.robots) takeable &= s.suitability_of(r.type, t) >= s.min_suitability;
    } else {
      takeable = std::any_of(s.robots.begin(), s.robots.end(), [&](const Robot& r) {
        return s.suitability_of(r.type, t) >= s.min_suitability;
      });
    }
    if (takeable) types.push_back(t);
  }
  if (types.empty()) {
    throw InputError(
        "generate: mixed_types: false needs a fleet of one kind (all ground or "
        "all aerial) so that every robot may take the go-to-goal tasks");
  }

  const int clusters = std::max(1, params.tasks / 50);
  std::vector<Eigen::Vector2d> centres;
  for (int c = 0; c < clusters; ++c) {
    centres.emplace_back(uniform(rng, 0.1 * side, 0.9 * side),
                         uniform(rng, 0.1 * side, 0.9 * side));
  }
  double cost_sum = 0.0;
  for (int j = 0; j < params.tasks; ++j) {
    Task t;
    t.id = j;
    t.type = types[uniform_int(rng, 0, static_cast<int>(types.size()) - 1)];
    double x, y;
    if (uniform01(rng) < params.clustered_share) {
      const Eigen::Vector2d& c = centres[uniform_int(rng, 0, clusters - 1)];
      x = std::clamp(c.x() + 0.05 * side * standard_normal(rng), 0.0, side);
      y = std::clamp(c.y() + 0.05 * side * standard_normal(rng), 0.0, side);
    } else {
      x = uniform(rng, 0, side);
      y = uniform(rng, 0, side);
    }
    t.geometry = random_geometry(t.type, rng);
    const bool flies = t.type == TaskType::kA2 || t.type == TaskType::kB || t.type == TaskType::kC;
    t.location = Eigen::Vector3d(x, y, flies ? t.geometry.height_m.value_or(2.0) : 0.0);
    t.cost = actuation_cost(t.type, t.geometry).value_or(0.0);
    cost_sum += t.cost;
    s.tasks.push_back(t);
  }

  // Prerequisite chains along a random order of the tasks: acyclic by construction.
  std::vector<int> order(params.tasks);
  std::iota(order.begin(), order.end(), 0);
  for (int k = params.tasks - 1; k > 0; --k) std::swap(order[k], order[uniform_int(rng, 0, k)]);
  const int chained = static_cast<int>(std::lround(params.chained_share * params.tasks));
  for (int k = 0; k < chained;) {
    const int length = std::min(uniform_int(rng, 2, params.max_chain_length), chained - k);
    for (int c = 1; c < length; ++c) {
      s.tasks[order[k + c]].prerequisites.push_back(s.tasks[order[k + c - 1]].id);
    }
    k += std::max(length, 1);
  }

  if (params.capacity_factor > 0.0) {
    const double tour = 0.7124 * std::sqrt(params.tasks * side * side);  // Beardwood et al.
    const double share = (tour + cost_sum) / params.robots;
    for (Robot& r : s.robots) r.capacity = params.capacity_factor * share;
  }
  return s;
}

}  // namespace tcf::alloc
