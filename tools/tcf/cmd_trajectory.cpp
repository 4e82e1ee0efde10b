// tcf trajectory cat FILE.tcft: the compact trajectory log (sim --trajectory-format compact)
// as the JSON lines of trajectory.jsonl, byte for byte. The whole file is checked before
// the first line is written, so a damaged file gives an error and no output.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "common/core/error.hpp"
#include "common/trajectory/compact_trajectory_file.hpp"
#include "tools/tcf/command.hpp"

namespace tcf::cli::cmd_trajectory {
namespace {

long check_all(const std::string& path) {
  trajectory::CompactTrajectoryReader reader(path);
  trajectory::StepRecord step;
  long steps = 0;
  while (reader.next(step)) ++steps;
  return steps;
}

void write_lines(const std::string& path, std::FILE* out) {
  trajectory::CompactTrajectoryReader reader(path);
  trajectory::StepRecord step;
  std::string lines;
  while (reader.next(step)) {
    trajectory::append_json_line(lines, step);
    if (lines.size() > (1u << 20)) {
      std::fwrite(lines.data(), 1, lines.size(), out);
      lines.clear();
    }
  }
  std::fwrite(lines.data(), 1, lines.size(), out);
}

void cat(const std::string& path, const std::string& out_path) {
  check_all(path);
  if (out_path.empty()) {
    write_lines(path, stdout);
    std::fflush(stdout);
    return;
  }
  const std::filesystem::path temporary = out_path + ".partial";
  std::FILE* out = std::fopen(temporary.c_str(), "wb");
  if (out == nullptr) throw InputError(out_path + ": cannot create");
  write_lines(path, out);
  const bool written = std::fclose(out) == 0;
  if (!written) throw InputError(out_path + ": cannot write");
  std::filesystem::rename(temporary, out_path);
}

void setup(CLI::App& app) {
  auto* sub = app.add_subcommand("trajectory", "Read a compact trajectory log (trajectory.tcft)");
  sub->require_subcommand(1);
  auto* cat_cmd = sub->add_subcommand(
      "cat", "Print it as the JSON lines of trajectory.jsonl, byte for byte (exit 2 if damaged)");
  static std::string file;
  static std::string out_path;
  cat_cmd->add_option("file", file, "trajectory.tcft (sim --trajectory-format compact)")
      ->required()
      ->check(CLI::ExistingFile);
  cat_cmd->add_option("--out", out_path, "Write to this file (default: standard output)");
  cat_cmd->callback([] { cat(file, out_path); });
}

const bool registered = tcf::cli::register_command(setup);

}  // namespace
}  // namespace tcf::cli::cmd_trajectory
