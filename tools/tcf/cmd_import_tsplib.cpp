// tcf import-tsplib FILE.tsp --robots M [--encoding thesis|mtsp|depot]
// Writes a TSPLIB instance as scenario YAML on stdout: the thesis's encoding of the
// single-depot min-max multiple TSP (Section 3.3.1), or a plain mTSP with return_to_start.
#include <iostream>
#include <string>

#include "common/scenario/scenario_io.hpp"
#include "coordinator/allocation/tsplib.hpp"
#include "tools/tcf/command.hpp"

namespace tcf::cli::cmd_import_tsplib {
namespace {

struct Flags {
  std::string file;
  int robots = 0;
  std::string encoding = "thesis";
};

void setup(CLI::App& app) {
  static Flags flags;
  auto* sub = app.add_subcommand(
      "import-tsplib", "Write a TSPLIB EUC_2D instance as a multi-robot scenario (YAML, stdout)");
  sub->add_option("file", flags.file, "TSPLIB .tsp file (EUC_2D, NODE_COORD_SECTION)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--robots,-m", flags.robots, "Number of robots (salesmen), >= 1")
      ->required()
      ->check(CLI::PositiveNumber);
  sub->add_option("--encoding", flags.encoding,
                  "thesis: city 1 is the depot, one go-to-goal task per other city, one "
                  "return-to-depot task per robot (only that robot, after every city; "
                  "Section 3.3.1). mtsp (alias depot): the standard min-max mTSP, city 1 the "
                  "depot, city tasks only, unrounded distances, routes return to start, so "
                  "--objective makespan is the longest tour")
      ->check(CLI::IsMember({"thesis", "mtsp", "depot"}))
      ->capture_default_str();
  sub->callback([] {
    const tcf::alloc::TsplibInstance instance = tcf::alloc::read_tsplib(flags.file);
    const auto encoding = flags.encoding == "thesis" ? tcf::alloc::TsplibEncoding::kThesis
                                                     : tcf::alloc::TsplibEncoding::kMtsp;
    const tcf::Scenario scenario = tcf::alloc::tsplib_scenario(instance, flags.robots, encoding);
    std::cout << "# " << instance.name << " (TSPLIB";
    if (!instance.comment.empty()) std::cout << ": " << instance.comment;
    std::cout << "), " << flags.robots << " robots, " << flags.encoding << " encoding\n";
    std::cout << tcf::to_yaml(scenario);
  });
}

const bool registered = tcf::cli::register_command(setup);

}  // namespace
}  // namespace tcf::cli::cmd_import_tsplib
