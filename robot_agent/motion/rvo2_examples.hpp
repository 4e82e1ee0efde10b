#pragma once
// RVO2's Blocks and Roadmap examples as crowd scenarios: 100 agents in four 5 x 5 blocks at
// the corners of a square, spacing 10 m, each going to the opposite corner between four
// square obstacles; RVO2's agent defaults (neighbour distance 15 m, 10 neighbours, tau 5 s,
// tau_obst 5 s, radius 2 m, V_max 2 m/s), dt 0.25 s. Each step every agent's preferred
// velocity is set as the example sets it: unit speed towards the goal (Blocks) or towards the
// visible roadmap vertex on the shortest roadmap path (Roadmap), plus a perturbation of at
// most 1e-4 m/s in a random direction (the examples draw it with std::rand(); here it comes
// from the scenario's seeded tcf::Rng). A run ends when every agent is within 20 m of its
// goal (the examples' reachedGoal: |p - goal|^2 <= 400).
#include "robot_agent/motion/crowd_scenarios.hpp"

namespace tcf::motion {

CrowdScenario blocks_scenario(Planner planner);
CrowdScenario roadmap_scenario(Planner planner);

}  // namespace tcf::motion
