#pragma once
// Shared by the libFuzzer targets of this folder. Bad input must end in tcf::InputError (a
// clear message, exit 2 in the programs); anything else (another exception, a signal, a
// sanitizer report) escapes and libFuzzer records the input as a crash.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>

#include "common/core/error.hpp"

namespace tcf::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Writes `contents` to a file of this process (for readers that take a path) and returns
/// its path; the next call with the same `name` overwrites it.
inline std::string temp_file(const std::string& contents, const std::string& name) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("tcf_fuzz_" + std::to_string(getpid()) + "_" + name);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << contents;
  return path.string();
}

/// Every value finite (checked one by one: a sum of finite doubles may overflow to inf).
inline bool all_finite(std::initializer_list<double> values) {
  for (const double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

/// A property a successful read must have (e.g. written back, it reads to the same model).
inline void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz property violated: %s\n", what);
    std::abort();
  }
}

}  // namespace tcf::fuzz
