// bench_obstacle_clearance: what the sim's ObstacleClearanceMonitor::observe costs per
// step with 1000 bodies (half UGVs beta, half UAVs rho at seeded altitudes 0-30 m, at
// seeded positions over the scenario's site), in an empty world (the check is skipped),
// among the campus's 7 obstacles and on the warehouse's 600 x 400-cell map. The mean over
// 200 steps, steady clock; the SeparationMonitor's step over the same bodies for scale.
// Prints one JSON object.
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "common/core/rng.hpp"
#include "common/scenario/scenario_io.hpp"
#include "sim/world/world.hpp"

namespace {

using namespace tcf;
using Clock = std::chrono::steady_clock;
constexpr int kBodies = 1000;
constexpr int kSteps = 200;

std::vector<sim::Body> bodies(const Scenario& s, Eigen::Vector2d lo, Eigen::Vector2d hi, Rng& rng) {
  std::vector<sim::Body> out(kBodies);
  for (int i = 0; i < kBodies; ++i) {
    sim::Body& b = out[static_cast<std::size_t>(i)];
    b.id = i;
    b.type = i % 2 == 0 ? RobotType::kBeta : RobotType::kRho;
    b.body_radius_m = s.params(b.type).body_radius_m;
    const Eigen::Vector2d p =
        lo + (hi - lo).cwiseProduct(Eigen::Vector2d(uniform01(rng), uniform01(rng)));
    b.state.position_m = {p.x(), p.y(), is_aerial(b.type) ? 30.0 * uniform01(rng) : 0.0};
  }
  return out;
}

template <typename Monitor>
double us_per_step(Monitor& monitor, const std::vector<sim::Body>& b) {
  const auto start = Clock::now();
  for (int k = 0; k < kSteps; ++k) monitor.observe(k, b);
  return std::chrono::duration<double>(Clock::now() - start).count() * 1e6 / kSteps;
}

nlohmann::json run(const std::string& name, const Scenario& s, Eigen::Vector2d lo,
                   Eigen::Vector2d hi) {
  Rng rng(20);
  const std::vector<sim::Body> b = bodies(s, lo, hi, rng);
  sim::ObstacleClearanceMonitor obstacles(s);
  obstacles.observe(-1, b);  // builds the obstacle sets of every band flown in
  sim::SeparationMonitor separation;
  const double obstacle_us = us_per_step(obstacles, b);
  return {{"world", name},
          {"bodies", kBodies},
          {"obstacles", s.environment.obstacles.size()},
          {"map", s.environment.map.has_value()},
          {"obstacle_check_us_per_step", obstacle_us},
          {"separation_us_per_step", us_per_step(separation, b)},
          {"min_obstacle_clearance_m", obstacles.record().clearance_m}};
}

}  // namespace

int main() {
  const std::string dir = std::string(TCF_SOURCE_DIR) + "/configs/scenarios/";
  const Scenario campus = load_scenario(dir + "campus.yaml");
  const Scenario warehouse = load_scenario(dir + "warehouse-shelves.yaml");
  Scenario open = campus;
  open.environment = {};
  nlohmann::json out = nlohmann::json::array();
  out.push_back(run("empty", open, {-30, -20}, {30, 20}));
  out.push_back(run("campus", campus, {-30, -20}, {30, 20}));
  out.push_back(run("warehouse", warehouse, {0, 0}, {30, 20}));
  std::cout << out.dump(2) << "\n";
}
