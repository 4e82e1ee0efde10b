// The ground-truth POI list `tcf evaluate-pois` reads from a YAML file
// (parse_ground_truth_pois).
#include "common/perception/poi_report.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto pois =
        tcf::perception::parse_ground_truth_pois(tcf::fuzz::text_of(data, size), "fuzz.yaml");
    tcf::fuzz::require(!pois.empty(), "a read list is not empty");
  } catch (const tcf::InputError&) {
  }
  return 0;
}
