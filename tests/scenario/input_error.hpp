#pragma once
// What the scenario tests share: the file an inline scenario text is read as, and the
// message of the InputError a read throws ("accepted" when it throws none).
#include <filesystem>
#include <functional>
#include <string>

#include "common/core/error.hpp"

namespace tcf::scenario_test {

inline const std::filesystem::path kOrigin =
    std::filesystem::path(TCF_SOURCE_DIR) / "configs/scenarios/inline.yaml";

inline std::string message_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace tcf::scenario_test
