// Synthetic scenario generator (see generator.hpp).
#include "coordinator/allocation/generator.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <unordered_map>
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

// Robot starts drawn uniformly in the side x side square, each redrawn while it lies closer
// than spacing (r_i + r_j) to an earlier one. A start that is far enough is kept as drawn
// and redraws do not consume the main stream, so only the robots that would have overlapped
// move; every other start and every task is as without the rule. Neighbours are found
// through a hash grid of cells `reach` wide (the largest required distance), so placing M
// robots costs O(M) expected, not O(M^2).
class StartPlacer {
 public:
  StartPlacer(double side, double reach) : side_(side), cell_(std::max(reach, 1e-9)) {}

  Eigen::Vector2d place(double radius, double spacing, Rng& rng) {
    constexpr int kAttempts = 10000;
    Eigen::Vector2d p(uniform(rng, 0, side_), uniform(rng, 0, side_));
    if (spacing <= 0.0) return p;
    if (!crowded(p, radius, spacing)) return keep(p, radius);
    // Redraws come from a generator of their own, seeded by the rejected draw, so the main
    // stream (later robots, every task) is the same as without the rule.
    Rng redraw(0x5eed'0000'0000'0000ULL ^ std::bit_cast<std::uint64_t>(p.x()) ^
               (std::bit_cast<std::uint64_t>(p.y()) << 1));
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
      p = Eigen::Vector2d(uniform(redraw, 0, side_), uniform(redraw, 0, side_));
      if (!crowded(p, radius, spacing)) return keep(p, radius);
    }
    std::ostringstream message;
    message << "generate: area_m: a " << side_ << " m square is too small to start "
            << placed_.size() + 1 << " robots " << spacing
            << " x (r_i + r_j) apart (start_spacing); give a larger area or a smaller spacing";
    throw InputError(message.str());
  }

 private:
  Eigen::Vector2d keep(const Eigen::Vector2d& p, double radius) {
    cells_[key(cell_of(p.x()), cell_of(p.y()))].push_back(placed_.size());
    placed_.push_back({p, radius});
    return p;
  }
  struct Placed {
    Eigen::Vector2d p;
    double radius;
  };
  std::int64_t cell_of(double v) const { return static_cast<std::int64_t>(std::floor(v / cell_)); }
  static std::int64_t key(std::int64_t cx, std::int64_t cy) { return cx * 4194304 + cy; }
  bool crowded(const Eigen::Vector2d& p, double radius, double spacing) const {
    const std::int64_t cx = cell_of(p.x()), cy = cell_of(p.y());
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (const std::size_t k : it->second) {
          const double least = spacing * (radius + placed_[k].radius);
          if ((placed_[k].p - p).squaredNorm() < least * least) return true;
        }
      }
    }
    return false;
  }

  double side_;
  double cell_;
  std::vector<Placed> placed_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells_;
};

}  // namespace

double auto_area_m(int tasks, int robots) {
  return std::max({100.0, 10.0 * std::sqrt(static_cast<double>(robots)),
                   2.0 * std::sqrt(static_cast<double>(tasks))});
}

std::optional<std::string> validate(const GeneratorParams& p) {
  if (p.tasks < 1 || p.tasks > 50000) return "tasks: must be in [1, 50000]";
  if (p.robots < 1 || p.robots > 10000) return "robots: must be in [1, 10000]";
  if (!(p.area_m >= 0.0 && p.area_m <= 1e7)) return "area_m: must be in [0, 1e7] (0: auto)";
  if (!(p.start_spacing >= 0.0 && p.start_spacing <= 100.0)) {
    return "start_spacing: must be in [0, 100]";
  }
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
  const double side =
      params.area_m > 0.0 ? params.area_m : auto_area_m(params.tasks, params.robots);

  // Robots: the first round(share * M) drive, the rest fly; types cycle within each kind.
  const int ground = static_cast<int>(std::lround(params.ground_share * params.robots));
  double largest_radius = 0.0;
  for (RobotType t : kAerial) largest_radius = std::max(largest_radius, s.params(t).radius_m);
  for (RobotType t : kGround) largest_radius = std::max(largest_radius, s.params(t).radius_m);
  StartPlacer placer(side, params.start_spacing * 2.0 * largest_radius);
  for (int i = 0; i < params.robots; ++i) {
    Robot r;
    r.id = i;
    r.type = i < ground ? kGround[i % 3] : kAerial[(i - ground) % 3];
    if (params.common_start) {
      r.start = Eigen::Vector3d(side / 2, side / 2, 0.0);
    } else {
      const Eigen::Vector2d p = placer.place(s.params(r.type).radius_m, params.start_spacing, rng);
      r.start = Eigen::Vector3d(p.x(), p.y(), 0.0);
    }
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
