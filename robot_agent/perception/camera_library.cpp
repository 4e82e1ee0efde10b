#include "robot_agent/perception/camera_library.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "common/core/error.hpp"
#include "common/perception/camera_model.hpp"

namespace tcf::perception {
namespace {

InputError at(const std::string& file, const YAML::Node& n, const std::string& key,
              const std::string& reason) {
  return InputError(file + ":" + std::to_string(n.Mark().line + 1) + ": " + key + ": " + reason);
}

// A key as text; a mapping or sequence used as a key (`{[1, 2]: x}`) is bad input, not a
// yaml-cpp exception.
std::string key_name(const std::string& file, const YAML::Node& key, const std::string& where) {
  if (!key.IsScalar()) throw at(file, key, where, "expected a key name");
  return key.Scalar();
}

double number(const std::string& file, const YAML::Node& n, const std::string& key) {
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw at(file, n, key, "must be a number");
  }
  if (!std::isfinite(v)) throw at(file, n, key, "must be finite");
  return v;
}

std::array<double, 6> pose6(const std::string& file, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() != 6) {
    throw at(file, n, key, "must be [x, y, z, roll, pitch, yaw]");
  }
  std::array<double, 6> out{};
  for (std::size_t i = 0; i < 6; ++i) out[i] = number(file, n[i], key);
  return out;
}

CameraConfig read_camera(const std::string& file, const std::string& name, const YAML::Node& n) {
  static const std::set<std::string> known = {"width_px",      "height_px",   "focal_px",
                                              "cx_px",         "cy_px",       "body_to_link",
                                              "link_to_image", "period_steps"};
  if (!n.IsMap()) throw at(file, n, name, "must be a mapping");
  for (const auto& kv : n) {
    const std::string key = key_name(file, kv.first, name);
    if (!known.count(key)) throw at(file, kv.first, name + "." + key, "unknown key");
  }
  for (const char* key : {"width_px", "height_px", "focal_px", "body_to_link", "link_to_image"}) {
    if (!n[key]) throw at(file, n, name, std::string("missing key '") + key + "'");
  }
  auto positive_int = [&](const char* key) {
    const double v = number(file, n[key], name + "." + key);
    if (v < 1 || v != std::floor(v))
      throw at(file, n[key], name + "." + key, "must be an integer >= 1");
    return static_cast<int>(v);
  };
  CameraConfig c;
  c.width_px = positive_int("width_px");
  c.height_px = positive_int("height_px");
  c.focal_px = number(file, n["focal_px"], name + ".focal_px");
  if (!(c.focal_px > 0.0)) throw at(file, n["focal_px"], name + ".focal_px", "must be > 0");
  c.cx_px = n["cx_px"] ? number(file, n["cx_px"], name + ".cx_px") : c.width_px / 2.0;
  c.cy_px = n["cy_px"] ? number(file, n["cy_px"], name + ".cy_px") : c.height_px / 2.0;
  c.body_to_link = pose6(file, n["body_to_link"], name + ".body_to_link");
  c.link_to_image = pose6(file, n["link_to_image"], name + ".link_to_image");
  if (n["period_steps"]) c.period_steps = positive_int("period_steps");
  validate_camera(c, file + ": " + name);
  return c;
}

}  // namespace

std::map<std::string, CameraConfig> load_camera_library(const std::filesystem::path& path) {
  const std::string file = path.string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw InputError(file + ": cannot read file");
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap() || root.size() == 0) {
    throw InputError(file + ": must be a mapping of camera names to cameras");
  }
  std::map<std::string, CameraConfig> out;
  for (const auto& kv : root) {
    const std::string name = key_name(file, kv.first, "camera name");
    out.emplace(name, read_camera(file, name, kv.second));
  }
  return out;
}

CameraConfig load_camera(const std::filesystem::path& path, const std::string& name) {
  const auto library = load_camera_library(path);
  const auto it = library.find(name);
  if (it == library.end()) {
    std::string names;
    for (const auto& [n, c] : library) names += (names.empty() ? "" : ", ") + n;
    throw InputError(path.string() + ": no camera '" + name + "' (have: " + names + ")");
  }
  return it->second;
}

}  // namespace tcf::perception
