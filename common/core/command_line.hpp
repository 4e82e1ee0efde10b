#pragma once
// The command-line parse every executable ends the same way: --help (or --version) printed
// and exit 0, a bad flag printed with its reason and exit kExitBadInput.
#include <CLI/CLI.hpp>
#include <optional>

#include "common/core/error.hpp"

namespace tcf {

/// Parses argv into `app`: the exit code when the process is to end now, else nullopt.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitBadInput;
  }
  return std::nullopt;
}

}  // namespace tcf
