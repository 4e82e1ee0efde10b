// The trajectory step's JSON line (hand-written expectation) and the compact codec: seeded
// steps integrated as the sim does (p + v dt, eq. A.22) decode to the same JSON bytes, and
// a body that moved so costs no number bytes but zeros.
#include "common/trajectory/trajectory_codec.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "common/core/error.hpp"
#include "common/geometry/transforms.hpp"

namespace tcf::trajectory {
namespace {

std::string line_of(const StepRecord& step) {
  std::string line;
  append_json_line(line, step);
  return line;
}

TEST(TrajectoryStep, JsonLineHasTheShippedLayout) {
  StepRecord step;
  step.step = 3;
  step.t_s = 0.30000000000000004;
  RobotRecord r;
  r.id = 7;
  r.x_m = 1.5;
  r.yaw_rad = -0.25;
  r.vx_mps = 0.1;
  r.task_id = 12;
  r.phase = Phase::kActive;
  r.done_now = {4, 5};
  step.robots = {r};
  EXPECT_EQ(line_of(step),
            "{\"step\":3,\"t\":0.30000000000000004,\"robots\":[{\"id\":7,\"x\":1.5,\"y\":0,"
            "\"z\":0,\"yaw\":-0.25,\"vx\":0.1,\"vy\":0,\"vz\":0,\"wz\":0,\"task\":12,"
            "\"phase\":\"active\",\"lost\":false,\"done\":[4,5]}]}\n");
  step.end_reason = "all \"done\"\n";
  step.robots.clear();
  EXPECT_EQ(line_of(step),
            "{\"step\":3,\"t\":0.30000000000000004,\"end\":\"all \\\"done\\\" \",\"robots\":[]}\n");
}

TEST(TrajectoryStep, PhaseNamesRoundTripAndOthersAreRefused) {
  for (const Phase p : {Phase::kIdle, Phase::kTravelling, Phase::kWaiting, Phase::kActive}) {
    EXPECT_EQ(phase_from_name(phase_name(p)), p);
  }
  EXPECT_THROW(phase_from_name("flying"), InputError);
}

// Steps of `robots` bodies over `steps` steps of dt: velocities change at random (a third
// of the bodies each step), poses integrate as the sim does, now and then a body jumps
// (a reset pose: its residual is not zero), tasks, phases, losses and done lists vary.
std::vector<StepRecord> seeded_steps(int robots, int steps, double dt, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> speed(-2.0, 2.0);
  std::uniform_int_distribution<int> pick(0, 99);
  std::vector<StepRecord> out(steps);
  std::vector<RobotRecord> bodies(robots);
  for (int i = 0; i < robots; ++i) bodies[i].id = 100 + i;
  for (int k = 0; k < steps; ++k) {
    for (RobotRecord& b : bodies) {
      if (pick(rng) < 33)
        std::tie(b.vx_mps, b.vy_mps, b.wz_radps) = std::tuple(speed(rng), speed(rng), speed(rng));
      b.vz_mps = pick(rng) < 10 ? speed(rng) : 0.0;
      b.x_m = b.x_m + b.vx_mps * dt;
      b.y_m = b.y_m + b.vy_mps * dt;
      b.z_m = b.z_m + b.vz_mps * dt;
      b.yaw_rad = geometry::wrap_angle(b.yaw_rad + b.wz_radps * dt);
      if (pick(rng) == 0) b.x_m = speed(rng) * 50;  // a jump
      b.task_id = pick(rng) < 5 ? pick(rng) - 1 : b.task_id;
      b.phase = static_cast<Phase>(pick(rng) % 4);
      b.lost = b.lost || pick(rng) == 1;
      b.done_now.clear();
      if (pick(rng) < 3) b.done_now = {pick(rng), pick(rng)};
    }
    out[k].step = k;
    out[k].t_s = k * dt;
    out[k].robots = bodies;
  }
  out.back().end_reason = "all tasks done";
  return out;
}

TEST(TrajectoryCodec, SeededStepsDecodeToTheSameJsonBytes) {
  for (const double dt : {0.1, 0.05, 0.25}) {
    const auto steps = seeded_steps(40, 200, dt, 11);
    StepEncoder encoder(dt);
    StepDecoder decoder(dt);
    for (const StepRecord& step : steps) {
      ASSERT_EQ(line_of(decoder.decode(encoder.encode(step))), line_of(step))
          << "dt " << dt << " step " << step.step;
    }
  }
}

TEST(TrajectoryCodec, BodiesIntegratedLikeTheSimCostOnlyZeroNumberBytes) {
  const double dt = 0.1;
  StepRecord step;
  step.robots.resize(50);
  for (int i = 0; i < 50; ++i) {
    RobotRecord& r = step.robots[i];
    r.id = i;
    std::tie(r.x_m, r.y_m, r.z_m, r.yaw_rad) = std::tuple(i * 1.37, -i * 0.71, 2.0, 0.3);
    std::tie(r.vx_mps, r.vy_mps, r.vz_mps, r.wz_radps) = std::tuple(0.9, -0.4, 0.05, 0.2);
  }
  StepEncoder encoder(dt);
  encoder.encode(step);
  step.step = 1;
  step.t_s = dt;
  for (RobotRecord& r : step.robots) {
    r.x_m = r.x_m + r.vx_mps * dt;
    r.y_m = r.y_m + r.vy_mps * dt;
    r.z_m = r.z_m + r.vz_mps * dt;
    r.yaw_rad = geometry::wrap_angle(r.yaw_rad + r.wz_radps * dt);
  }
  const std::string record = encoder.encode(step);
  // 8 step + 8 time + 1 + 4 + 4 count, 50 x (4 id + 4 task + 1 phase + 2 done count),
  // then 8 columns x 50 x 8 bytes of residuals.
  const std::size_t numbers_at = 25 + 50 * 11;
  ASSERT_EQ(record.size(), numbers_at + 8 * 50 * 8);
  // Everything after the header is zero: ids, tasks, phases, done counts as before, and every
  // residual (the time is step x dt too).
  EXPECT_TRUE(std::all_of(record.begin() + 8, record.begin() + 21, [](char c) { return c == 0; }));
  EXPECT_TRUE(std::all_of(record.begin() + 25, record.end(), [](char c) { return c == 0; }));
}

TEST(TrajectoryCodec, MalformedRecordsAreRefusedWithTheirReason) {
  StepEncoder encoder(0.1);
  const auto steps = seeded_steps(3, 2, 0.1, 5);
  const std::string record = encoder.encode(steps[0]);
  for (std::size_t cut = 0; cut < record.size(); ++cut) {
    StepDecoder decoder(0.1);
    EXPECT_THROW(decoder.decode(std::string_view(record).substr(0, cut)), InputError) << cut;
  }
  StepDecoder decoder(0.1);
  EXPECT_THROW(decoder.decode(record + "x"), InputError);
  std::string bad_phase = record;
  bad_phase[25 + 3 * 8] = 9;  // the first robot's phase code
  try {
    StepDecoder fresh(0.1);
    fresh.decode(bad_phase);
    FAIL() << "a bad phase code was read";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bad phase code");
  }
}

}  // namespace
}  // namespace tcf::trajectory
