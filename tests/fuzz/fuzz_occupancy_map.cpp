// ROS map_server maps: the input is split at its first NUL into the map YAML and the PGM
// image it names (m.pgm); parse_pgm also gets the whole input. Every input is read or
// rejected with InputError; a read map has one occupancy flag per cell.
#include "common/scenario/occupancy_map.hpp"
#include "common/scenario/pgm_image.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = tcf::fuzz::text_of(data, size);
  try {
    const tcf::GreyImage image = tcf::parse_pgm(text);
    tcf::fuzz::require(image.pixels.size() == static_cast<std::size_t>(image.width) *
                                                  static_cast<std::size_t>(image.height),
                       "one value a pixel");
  } catch (const tcf::InputError&) {
  }
  const std::size_t nul = text.find('\0');
  const std::string yaml = text.substr(0, nul);
  const std::string pgm = nul == std::string::npos ? "" : text.substr(nul + 1);
  // The image is named m.pgm beside the YAML: temp_file prefixes names with the pid.
  const std::string image_path = tcf::fuzz::temp_file(pgm, "m.pgm");
  const std::string image_name = std::filesystem::path(image_path).filename().string();
  std::string with_name = yaml;
  for (std::size_t at = with_name.find("m.pgm"); at != std::string::npos;
       at = with_name.find("m.pgm", at + image_name.size())) {
    with_name.replace(at, 5, image_name);
  }
  try {
    const tcf::OccupancyGrid grid =
        tcf::load_occupancy_map(tcf::fuzz::temp_file(with_name, "map.yaml"));
    tcf::fuzz::require(grid.occupied.size() == static_cast<std::size_t>(grid.width_cells) *
                                                   static_cast<std::size_t>(grid.height_cells),
                       "one flag a cell");
    tcf::fuzz::require(grid.resolution_m > 0.0, "positive resolution");
  } catch (const tcf::InputError&) {
  }
  return 0;
}
