#include "common/scenario/occupancy_map.hpp"

#include <fmt/format.h>

#include "common/core/error.hpp"
#include "common/scenario/yaml_reader.hpp"

namespace tcf {

namespace fs = std::filesystem;

void set_occupancy(const GreyImage& image, OccupancyGrid& grid) {
  grid.width_cells = image.width;
  grid.height_cells = image.height;
  grid.occupied.assign(image.pixels.size(), 0);
  const double max_value = image.max_value;
  for (int top_row = 0; top_row < image.height; ++top_row) {
    const int row = image.height - 1 - top_row;  // image rows run top-down, the grid's up
    for (int column = 0; column < image.width; ++column) {
      const auto index = static_cast<std::size_t>(top_row) * image.width + column;
      const double value = image.pixels[index];
      const double p = grid.negate ? value / max_value : (max_value - value) / max_value;
      grid.occupied[static_cast<std::size_t>(row) * image.width + column] =
          p < grid.free_thresh ? 0 : 1;  // p > occupied_thresh occupied, between unknown
    }
  }
}

namespace {

bool read_negate(const YamlField& field) {
  const std::string text = field.as_string();
  if (text == "0") return false;
  if (text == "1") return true;
  return field.as_bool();
}

GreyImage read_image(const YamlField& field, const fs::path& path) {
  std::string bytes;
  try {
    bytes = read_text_file(path.string());
  } catch (const InputError&) {
    field.fail(fmt::format("cannot read '{}': no such file", field.as_string()));
  }
  try {
    return parse_pgm(bytes);
  } catch (const InputError& e) {
    field.fail(fmt::format("{}: {}", field.as_string(), e.what()));
  }
}

}  // namespace

OccupancyGrid load_occupancy_map(const fs::path& map_yaml) {
  const std::string file = map_yaml.string();
  const YamlField root{parse_yaml_text(read_text_file(file), file), file, ""};
  root.expect_map({"image", "resolution", "origin"},
                  {"negate", "occupied_thresh", "free_thresh", "mode"});
  OccupancyGrid grid;
  grid.source_path = file;
  grid.resolution_m = root.child("resolution").as_number_in(1e-4, 1e3);
  const auto origin = root.child("origin").as_numbers(3);
  grid.origin_m = {origin[0], origin[1]};
  if (origin[2] != 0.0) {
    root.child("origin").element(2).fail("a rotated map (yaw != 0) is not supported");
  }
  if (root.has("negate")) grid.negate = read_negate(root.child("negate"));
  if (root.has("occupied_thresh")) {
    grid.occupied_thresh = root.child("occupied_thresh").as_number_in(0.0, 1.0);
  }
  if (root.has("free_thresh")) grid.free_thresh = root.child("free_thresh").as_number_in(0.0, 1.0);
  if (grid.free_thresh > grid.occupied_thresh) {
    root.child("free_thresh")
        .fail(fmt::format("must be <= occupied_thresh {}", grid.occupied_thresh));
  }
  if (root.has("mode")) {
    const YamlField mode = root.child("mode");
    if (mode.as_string() != "trinary" && mode.as_string() != "scale") {
      mode.fail(fmt::format("'{}' not supported (trinary or scale)", mode.as_string()));
    }
  }
  const YamlField image = root.child("image");
  const fs::path named(image.as_string());
  const fs::path path = named.is_absolute() ? named : map_yaml.parent_path() / named;
  grid.image_path = path.string();
  set_occupancy(read_image(image, path), grid);
  return grid;
}

}  // namespace tcf
