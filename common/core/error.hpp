#pragma once
// Errors that cross a process edge. InputError is bad user input (file, flag, message):
// processes print its message and exit with code 2.
#include <stdexcept>
#include <string>

namespace tcf {

/// Bad input: the message names the file, key or line and the reason.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// Exit code for bad input, shared by every executable.
inline constexpr int kExitBadInput = 2;

}  // namespace tcf
