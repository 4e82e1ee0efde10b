// tcf validate FILE...: reads and validates scenario files (the reader's checks, then the
// environment's: robots and task paths reachable); prints "FILE: ok" or the error.
#include <iostream>

#include "common/core/error.hpp"
#include "common/environment/environment_validate.hpp"
#include "common/motion/task_waypoints.hpp"
#include "common/scenario/scenario_io.hpp"
#include "tools/tcf/command.hpp"

namespace tcf::cli::cmd_validate {
namespace {

void setup(CLI::App& app) {
  auto* sub =
      app.add_subcommand("validate", "Validate scenario YAML files (exit 2 on the first bad one)");
  static std::vector<std::string> files;
  sub->add_option("files", files, "Scenario YAML files")->required()->check(CLI::ExistingFile);
  sub->callback([] {
    for (const auto& file : files) {
      const tcf::Scenario scenario = tcf::load_scenario(file);
      tcf::environment::validate_environment(scenario, tcf::motion::task_waypoints(scenario));
      std::cout << file << ": ok (" << scenario.robots.size() << " robots, "
                << scenario.tasks.size() << " tasks, " << scenario.pois.size() << " pois)\n";
    }
  });
}

const bool registered = tcf::cli::register_command(setup);

}  // namespace
}  // namespace tcf::cli::cmd_validate
