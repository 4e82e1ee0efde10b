// One task as YAML text (parse_task_text, the form online requests use); what is read
// round-trips through task_to_yaml to an equal Task.
#include "common/scenario/scenario_io.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const tcf::Scenario scenario =
      tcf::load_scenario(std::filesystem::path(TCF_SOURCE_DIR) / "configs/scenarios/6T-2R.yaml");
  tcf::Task task;
  try {
    task = tcf::parse_task_text(tcf::fuzz::text_of(data, size), scenario);
  } catch (const tcf::InputError&) {
    return 0;
  }
  tcf::Task again;
  try {
    again = tcf::parse_task_text(tcf::task_to_yaml(task), scenario);
  } catch (const tcf::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    tcf::fuzz::require(false, "task_to_yaml of a valid task reads back");
  }
  tcf::fuzz::require(again == task, "task round-trips");
  return 0;
}
