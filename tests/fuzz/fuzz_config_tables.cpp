// The shared tables a scenario refers to: suitability (load_suitability), robot types
// with their cameras (load_robot_types) and the camera library the agents and the
// perception tools read (load_camera_library), each given the same input.
#include "common/scenario/config_tables.hpp"
#include "robot_agent/perception/camera_library.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Named cameras come from cameras.yaml beside the table: the shipped one.
  static const bool cameras_copied =
      std::filesystem::copy_file(std::string(TCF_SOURCE_DIR) + "/configs/cameras.yaml",
                                 std::filesystem::temp_directory_path() / "cameras.yaml",
                                 std::filesystem::copy_options::overwrite_existing);
  (void)cameras_copied;
  const std::string text = tcf::fuzz::text_of(data, size);
  const std::string path = tcf::fuzz::temp_file(text, "table.yaml");
  try {
    tcf::load_suitability(path);
  } catch (const tcf::InputError&) {
  }
  try {
    tcf::load_robot_types(path);
  } catch (const tcf::InputError&) {
  }
  try {
    tcf::perception::load_camera_library(path);
  } catch (const tcf::InputError&) {
  }
  return 0;
}
