#pragma once
// The result of a pure validator of received input (a DDS sample): the converted value, or
// the reason it is rejected. Pure (no DDS call, no log) so that libFuzzer can drive it
// (tests/fuzz/fuzz_dds_samples.cpp); the caller logs the reason.
#include <string>
#include <variant>

namespace tcf {

template <class T>
using Checked = std::variant<T, std::string>;

/// The reason `c` was rejected, or nullptr when it holds a value.
template <class T>
const std::string* rejection(const Checked<T>& c) {
  return std::get_if<std::string>(&c);
}

}  // namespace tcf
