#pragma once
// Named camera models (configs/cameras.yaml): name -> tcf::CameraConfig.
#include <filesystem>
#include <map>
#include <string>

#include "common/scenario/scenario.hpp"

namespace tcf::perception {

/// Reads a cameras file (keys as in configs/cameras.yaml). Throws InputError
/// "file:line: key: reason" for unknown or missing keys and invalid values.
std::map<std::string, CameraConfig> load_camera_library(const std::filesystem::path& path);

/// One camera by name from a cameras file; InputError if absent.
CameraConfig load_camera(const std::filesystem::path& path, const std::string& name);

}  // namespace tcf::perception
