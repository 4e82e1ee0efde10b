#include "coordinator/mission/process_restarts.hpp"

#include <fmt/format.h>

#include <charconv>
#include <filesystem>
#include <fstream>

#include "common/core/error.hpp"

namespace tcf::mission {
namespace {
int count_at(const nlohmann::json& value, const std::string& path, const std::string& key) {
  if (!value.is_number_integer() || value.get<long long>() < 0 ||
      value.get<long long>() > 1000000) {
    throw InputError(fmt::format("{}: {}: not a restart count (a whole number >= 0)", path, key));
  }
  return value.get<int>();
}
}  // namespace

ProcessRestarts read_process_restarts(const std::string& path) {
  ProcessRestarts restarts;
  if (!std::filesystem::exists(path)) return restarts;
  std::ifstream in(path);
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not JSON: {}", path, e.what()));
  }
  if (!j.is_object()) throw InputError(path + ": not a JSON object");
  for (const char* key : {"sim", "coordinator", "agents"}) {
    if (!j.contains(key)) throw InputError(fmt::format("{}: {}: missing", path, key));
  }
  restarts.sim = count_at(j["sim"], path, "sim");
  restarts.coordinator = count_at(j["coordinator"], path, "coordinator");
  if (!j["agents"].is_object()) throw InputError(path + ": agents: not an object");
  for (const auto& [key, value] : j["agents"].items()) {
    int id = -1;
    const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), id);
    if (ec != std::errc() || end != key.data() + key.size() || id < 0) {
      throw InputError(fmt::format("{}: agents: '{}' is not a robot id", path, key));
    }
    restarts.agents[id] = count_at(value, path, "agents." + key);
  }
  return restarts;
}

nlohmann::json to_json(const ProcessRestarts& restarts) {
  nlohmann::json agents = nlohmann::json::object();
  for (const auto& [id, n] : restarts.agents) agents[std::to_string(id)] = n;
  return {{"sim", restarts.sim}, {"coordinator", restarts.coordinator}, {"agents", agents}};
}

}  // namespace tcf::mission
