// tcf generate --tasks N --robots M [--seed S] [--area A] [--start-spacing K] [--ground-share G]
//              [--chained-share P] [--max-chain L] [--capacity-factor K] [--clustered-share C]
//              [--single-kind] [--common-start] [--return-to-start] [--name NAME] [--out FILE]
// Writes a seeded synthetic scenario (coordinator/allocation/generator.hpp) as YAML: a mixed
// aerial/ground fleet, tasks of every type with suitability (Table A.9), optional capacities
// and prerequisite chains. Same flags and seed, same file.
#include <fstream>
#include <iostream>
#include <string>

#include "common/core/error.hpp"
#include "common/scenario/scenario_io.hpp"
#include "coordinator/allocation/generator.hpp"
#include "tools/tcf/command.hpp"

namespace tcf::cli::cmd_generate {
namespace {

struct Flags {
  tcf::alloc::GeneratorParams params;
  unsigned long long seed = 1;
  bool single_kind = false;
  std::string out;
};

void setup(CLI::App& app) {
  static Flags flags;
  auto& p = flags.params;
  auto* sub = app.add_subcommand("generate", "Write a seeded synthetic scenario (YAML)");
  sub->add_option("--tasks", p.tasks, "Number of tasks, 1..50000")->required();
  sub->add_option("--robots", p.robots, "Number of robots, 1..10000")->required();
  sub->add_option("--seed", flags.seed, "Random seed (same seed, same scenario)")
      ->capture_default_str();
  sub->add_option("--area", p.area_m,
                  "Side of the square work area (m); 0: max(100, 10 sqrt(robots), 2 sqrt(tasks))")
      ->capture_default_str();
  sub->add_option("--start-spacing", p.start_spacing,
                  "Least distance between robot starts, in multiples of the sum of their "
                  "radii radius_m (configs/robot_types.yaml); 0: starts may overlap")
      ->capture_default_str();
  sub->add_option("--ground-share", p.ground_share,
                  "Share of ground robots (beta, epsilon, tau), the rest fly, in [0, 1]")
      ->capture_default_str();
  sub->add_option("--chained-share", p.chained_share,
                  "Share of tasks in prerequisite chains, in [0, 1]")
      ->capture_default_str();
  sub->add_option("--max-chain", p.max_chain_length, "Longest prerequisite chain, >= 2")
      ->capture_default_str();
  sub->add_option("--capacity-factor", p.capacity_factor,
                  "Capacity as a multiple of an even share of the estimated route length; 0: "
                  "unlimited")
      ->capture_default_str();
  sub->add_option("--clustered-share", p.clustered_share,
                  "Share of tasks around cluster centres, in [0, 1]")
      ->capture_default_str();
  sub->add_flag("--single-kind", flags.single_kind,
                "Only go-to-goal tasks every robot may take (needs an all-ground or all-aerial "
                "fleet, e.g. --ground-share 1)");
  sub->add_flag("--common-start", p.common_start, "Every robot starts at the area centre");
  sub->add_flag("--return-to-start", p.return_to_start, "Routes end at their start");
  sub->add_option("--name", p.name, "Scenario name (default gen-<N>T-<M>R)");
  sub->add_option("--out", flags.out, "Output file (default: stdout)");
  sub->callback([] {
    flags.params.mixed_types = !flags.single_kind;
    tcf::Rng rng(flags.seed);
    const tcf::Scenario scenario = tcf::alloc::generate_scenario(flags.params, rng);
    const std::string text = "# tcf generate --tasks " + std::to_string(flags.params.tasks) +
                             " --robots " + std::to_string(flags.params.robots) + " --seed " +
                             std::to_string(flags.seed) + "\n" + tcf::to_yaml(scenario);
    if (flags.out.empty()) {
      std::cout << text;
      return;
    }
    std::ofstream file(flags.out);
    if (!file) throw tcf::InputError("--out: cannot write " + flags.out);
    file << text;
  });
}

const bool registered = tcf::cli::register_command(setup);

}  // namespace
}  // namespace tcf::cli::cmd_generate
