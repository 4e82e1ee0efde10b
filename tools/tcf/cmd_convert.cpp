// tcf convert TASKS.csv ROBOTS.csv: the thesis's CSV task list and robots file as scenario YAML.
#include <iostream>

#include "common/scenario/scenario_io.hpp"
#include "tools/tcf/command.hpp"

namespace tcf::cli::cmd_convert {
namespace {

void setup(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "convert", "Convert a thesis CSV task list (Table A.3 columns) and robots CSV to YAML");
  static std::string tasks_csv;
  static std::string robots_csv;
  static std::string name;
  sub->add_option("tasks_csv", tasks_csv, "index,x,y,type,cost,prerequisites")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("robots_csv", robots_csv, "id,type,x,y,capacity")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--name", name, "Scenario name (default: the tasks file's stem)");
  sub->callback([] {
    tcf::Scenario scenario = tcf::load_thesis_csv(tasks_csv, robots_csv);
    if (!name.empty()) scenario.name = name;
    std::cout << tcf::to_yaml(scenario);  // built fully before anything is written
  });
}

const bool registered = tcf::cli::register_command(setup);

}  // namespace
}  // namespace tcf::cli::cmd_convert
