#include "sim/world/world.hpp"

#include <algorithm>
#include <stdexcept>

namespace tcf::sim {

World::World(const Scenario& scenario, double dt_s) : dt_s_(dt_s), obstacle_clearance_(scenario) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("World: dt_s must be > 0");
  bodies_.reserve(scenario.robots.size());
  for (const Robot& robot : scenario.robots) {
    const RobotTypeParams& params = scenario.params(robot.type);
    Body body;
    body.id = robot.id;
    body.type = robot.type;
    body.model = motion::model_for(robot.type);
    body.limits = motion::limits_from(params);
    body.state.position_m = robot.start;
    body.state.yaw_rad = robot.start_yaw_rad;
    body.radius_m = params.radius_m;
    body.body_radius_m = params.body_radius_m;
    bodies_.push_back(body);
  }
  separation_.observe(step_, bodies_);
  obstacle_clearance_.observe(step_, bodies_);
}

int World::index_of(int robot_id) const {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (bodies_[i].id == robot_id) return static_cast<int>(i);
  }
  return -1;
}

void World::set_lost(int index) {
  Body& body = bodies_.at(static_cast<std::size_t>(index));
  body.lost = true;
  body.state.velocity_mps.setZero();
  body.state.yaw_rate_radps = 0.0;
}

namespace {
// A lost robot: a UAV descends at its maximum vertical speed to the ground (no lower), a
// UGV stands still.
motion::ControlInput failsafe_input(const Body& body, double dt_s) {
  motion::ControlInput input;
  if (is_aerial(body.type) && body.state.position_m.z() > 0.0) {
    input.vertical_mps =
        -std::min(body.limits.max_vertical_speed_mps, body.state.position_m.z() / dt_s);
  }
  return input;
}
}  // namespace

void World::advance(std::span<const motion::ControlInput> inputs) {
  if (inputs.size() != bodies_.size()) throw std::invalid_argument("World: one input per body");
  // Phase 1: every next state from the same snapshot.
  std::vector<motion::RobotState> next(bodies_.size());
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const Body& body = bodies_[i];
    const motion::ControlInput input =
        body.lost ? failsafe_input(body, dt_s_)
                  : motion::clamp_input(body.model, inputs[i], body.limits);
    next[i] = motion::integrate(body.model, body.state, input, dt_s_);
  }
  // Phase 2: apply.
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    Body& body = bodies_[i];
    body.travelled_m += (next[i].position_m.head<2>() - body.state.position_m.head<2>()).norm();
    body.state = next[i];
  }
  ++step_;
  separation_.observe(step_, bodies_);
  obstacle_clearance_.observe(step_, bodies_);
}

namespace {
// Eigen vectors are not trivially copyable: their doubles one by one.
void put_state(ByteWriter& out, const motion::RobotState& s) {
  for (int a = 0; a < 3; ++a) out.put(s.position_m[a]);
  out.put(s.yaw_rad);
  for (int a = 0; a < 3; ++a) out.put(s.velocity_mps[a]);
  out.put(s.yaw_rate_radps);
}
motion::RobotState get_state(ByteReader& in) {
  motion::RobotState s;
  for (int a = 0; a < 3; ++a) s.position_m[a] = in.get<double>();
  s.yaw_rad = in.get<double>();
  for (int a = 0; a < 3; ++a) s.velocity_mps[a] = in.get<double>();
  s.yaw_rate_radps = in.get<double>();
  return s;
}
}  // namespace

void World::save(ByteWriter& out) const {
  out.put(step_);
  out.put<std::uint64_t>(bodies_.size());
  for (const Body& body : bodies_) {
    put_state(out, body.state);
    out.put(body.lost);
    out.put(body.travelled_m);
  }
  out.put(separation_.record());
  out.put(obstacle_clearance_.record());
}

void World::restore(ByteReader& in) {
  const auto step = in.get<long long>();
  if (in.get<std::uint64_t>() != bodies_.size()) {
    throw std::runtime_error("another number of robots than the scenario's");
  }
  step_ = step;
  for (Body& body : bodies_) {
    body.state = get_state(in);
    body.lost = in.get<bool>();
    body.travelled_m = in.get<double>();
  }
  separation_.restore(in.get<SeparationRecord>());
  obstacle_clearance_.restore(in.get<ObstacleClearanceRecord>());
}

}  // namespace tcf::sim
