#pragma once
// Process log lines on stderr, "[<process>] <level>: <message>", one line each, flushed.
// Rejected DDS messages are logged with log_error and otherwise ignored.
#include <fmt/format.h>

#include <cstdio>
#include <string>
#include <utility>

namespace tcf::log {

/// Name printed in front of every line (e.g. "sim", "coordinator", "r0").
void set_process_name(std::string name);
const std::string& process_name();

void write_line(const char* level, const std::string& message);

template <class... Args>
void info(fmt::format_string<Args...> format, Args&&... args) {
  write_line("info", fmt::format(format, std::forward<Args>(args)...));
}
template <class... Args>
void warn(fmt::format_string<Args...> format, Args&&... args) {
  write_line("warning", fmt::format(format, std::forward<Args>(args)...));
}
template <class... Args>
void error(fmt::format_string<Args...> format, Args&&... args) {
  write_line("error", fmt::format(format, std::forward<Args>(args)...));
}

}  // namespace tcf::log
