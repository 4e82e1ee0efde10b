#include "common/dds/process.hpp"

#include <filesystem>

#include "common/core/error.hpp"
#include "common/dds/error.hpp"
#include "common/dds/log.hpp"
#include "common/dds/shutdown.hpp"
#include "common/scenario/scenario_io.hpp"

namespace tcf::process {

Scenario load_scenario_arg(const std::string& scenario_path, const std::string& robots_csv) {
  if (std::filesystem::path(scenario_path).extension() == ".csv") {
    if (robots_csv.empty()) {
      throw InputError(scenario_path + ": a CSV task list needs --robots-csv (Table A.4)");
    }
    return load_thesis_csv(scenario_path, robots_csv);
  }
  return load_scenario(scenario_path);
}

int run_main(const std::string& process_name, const std::function<int()>& body) {
  log::set_process_name(process_name);
  dds::install_stop_handlers();
  try {
    return body();
  } catch (const InputError& e) {
    log::error("{}", e.what());
    return kExitBadInput;
  } catch (const dds::DdsError& e) {
    log::error("DDS: {}", e.what());
    return kExitFailure;
  } catch (const std::exception& e) {
    log::error("{}", e.what());
    return kExitFailure;
  }
}

}  // namespace tcf::process
