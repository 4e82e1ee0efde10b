#pragma once
// Sub-command registry of the `tcf` CLI. Each cmd_*.cpp in this folder registers its
// sub-command from a static initializer, so adding a command touches no shared file:
//
//   static const bool registered = tcf::cli::register_command(
//       [](CLI::App& app) { auto* sub = app.add_subcommand("crowd", "..."); ... });
//
// A sub-command's callback throws tcf::InputError for bad input (exit 2) and may call
// tcf::cli::set_exit_code() for other non-zero results.
#include <CLI/CLI.hpp>
#include <functional>
#include <source_location>

namespace tcf::cli {

using CommandSetup = std::function<void(CLI::App& app)>;

/// Adds a sub-command; returns true so it can initialise a static. The sub-commands are set up
/// in the order of their files' names (cmd_allocate.cpp first), not of the static initialisers,
/// whose order across translation units (unity batches) is the linker's.
bool register_command(CommandSetup setup,
                      std::source_location where = std::source_location::current());

/// Exit code the process returns after the sub-command's callback (default 0).
void set_exit_code(int code);

}  // namespace tcf::cli
