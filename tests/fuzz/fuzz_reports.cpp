// The JSON reports `tcf evaluate-pois` and `tcf plot mission` read: the POI report
// (parse_poi_report) and the coordinator's mission report (read_mission_report), each
// given the same input.
#include "common/plot/mission_data.hpp"
#include "common/perception/poi_report.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = tcf::fuzz::text_of(data, size);
  try {
    tcf::perception::parse_poi_report(text, "fuzz.json", "");
  } catch (const tcf::InputError&) {
  }
  try {
    tcf::plot::read_mission_report(tcf::fuzz::temp_file(text, "report.json"));
  } catch (const tcf::InputError&) {
  }
  return 0;
}
