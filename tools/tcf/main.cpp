// tcf: the command-line front end to TCF's libraries (no DDS but `tcf request`, a client of
// the running coordinator). Sub-commands live in cmd_*.cpp and register themselves
// (command.hpp).
#include <iostream>
#include <map>
#include <string>

#include "common/core/error.hpp"
#include "tools/tcf/command.hpp"

namespace tcf::cli {
namespace {
std::multimap<std::string, CommandSetup>& registry() {  // by source file name
  static std::multimap<std::string, CommandSetup> commands;
  return commands;
}
int& exit_code() {
  static int code = 0;
  return code;
}
}  // namespace

bool register_command(CommandSetup setup, std::source_location where) {
  registry().emplace(where.file_name(), std::move(setup));
  return true;
}

void set_exit_code(int code) { exit_code() = code; }

}  // namespace tcf::cli

int main(int argc, char** argv) {
  CLI::App app{"tcf: task coordination framework for heterogeneous UAV/UGV fleets"};
  app.require_subcommand(1);
  for (const auto& [file, setup] : tcf::cli::registry()) setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : tcf::kExitBadInput;
  } catch (const tcf::InputError& e) {
    std::cerr << "tcf: " << e.what() << "\n";
    return tcf::kExitBadInput;
  } catch (const std::exception& e) {
    // A bug, not bad input (tests/fuzz looks for these): still a message, never a signal.
    std::cerr << "tcf: internal error: " << e.what() << "\n";
    return 1;
  }
  return tcf::cli::exit_code();
}
