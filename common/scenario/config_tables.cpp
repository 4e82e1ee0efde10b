#include "common/scenario/config_tables.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "common/scenario/yaml_reader.hpp"

namespace tcf {
namespace {

std::array<double, 6> read_pose6(const YamlField& field) {
  const auto values = field.as_numbers(6);
  std::array<double, 6> pose{};
  for (int i = 0; i < 6; ++i) pose[i] = values[i];
  return pose;
}

CameraConfig read_camera(const YamlField& field) {
  field.expect_map({"width_px", "height_px", "focal_px", "body_to_link", "link_to_image"},
                   {"cx_px", "cy_px", "period_steps"});
  CameraConfig camera;
  camera.width_px = field.child("width_px").as_int(1);
  camera.height_px = field.child("height_px").as_int(1);
  camera.focal_px = field.child("focal_px").as_number_in(1e-6, 1e9);
  camera.cx_px = field.has("cx_px") ? field.child("cx_px").as_number() : camera.width_px / 2.0;
  camera.cy_px = field.has("cy_px") ? field.child("cy_px").as_number() : camera.height_px / 2.0;
  camera.body_to_link = read_pose6(field.child("body_to_link"));
  camera.link_to_image = read_pose6(field.child("link_to_image"));
  if (field.has("period_steps")) camera.period_steps = field.child("period_steps").as_int(1);
  return camera;
}

/// A camera given inline, or by name of an entry of cameras.yaml beside the robot types file.
CameraConfig read_camera_or_name(const YamlField& field, const std::string& robot_types_path) {
  if (!field.node.IsScalar()) return read_camera(field);
  const std::string name = field.as_string();
  const std::string cameras_path =
      (std::filesystem::path(robot_types_path).parent_path() / "cameras.yaml").string();
  const YamlField cameras{parse_yaml_text(read_text_file(cameras_path), cameras_path), cameras_path,
                          ""};
  if (!cameras.has(name)) field.fail(fmt::format("no camera '{}' in {}", name, cameras_path));
  return read_camera(cameras.child(name));
}

RobotTypeParams read_robot_type(const YamlField& field, const std::string& path) {
  field.expect_map({"radius_m", "body_radius_m", "max_speed_mps", "max_yaw_rate_radps"},
                   {"cruise_height_m", "camera"});
  RobotTypeParams params;
  params.radius_m = field.child("radius_m").as_number_in(1e-6, 1e6);
  params.body_radius_m = field.child("body_radius_m").as_number_in(1e-6, params.radius_m);
  params.max_speed_mps = field.child("max_speed_mps").as_number_in(1e-6, 1e6);
  params.max_yaw_rate_radps = field.child("max_yaw_rate_radps").as_number_in(1e-6, 1e6);
  if (field.has("cruise_height_m")) {
    params.cruise_height_m = field.child("cruise_height_m").as_non_negative();
  }
  if (field.has("camera")) params.camera = read_camera_or_name(field.child("camera"), path);
  return params;
}

RobotType robot_type_key(const YamlField& key_field) {
  const std::string name = key_field.as_string();
  const auto type = robot_type_from_string(name);
  if (!type) key_field.fail(fmt::format("unknown robot type '{}'", name));
  return *type;
}

}  // namespace

std::array<RobotTypeParams, kRobotTypeCount> load_robot_types(const std::string& path) {
  const YamlField root{parse_yaml_text(read_text_file(path), path), path, ""};
  if (!root.node.IsMap()) root.fail("expected a mapping of robot types");
  std::array<RobotTypeParams, kRobotTypeCount> table{};
  std::array<bool, kRobotTypeCount> seen{};
  for (const auto& entry : root.node) {
    const YamlField key{entry.first, path, root.key_name(entry.first)};
    const RobotType type = robot_type_key(key);
    table[static_cast<int>(type)] = read_robot_type(root.child(key.key), path);
    seen[static_cast<int>(type)] = true;
  }
  for (int i = 0; i < kRobotTypeCount; ++i) {
    if (!seen[i]) root.fail(fmt::format("missing robot type '{}'", to_string(RobotType(i))));
  }
  return table;
}

SuitabilityTable load_suitability(const std::string& path) {
  const YamlField root{parse_yaml_text(read_text_file(path), path), path, ""};
  if (!root.node.IsMap()) root.fail("expected a mapping robot type -> {task type: value}");
  SuitabilityTable table{};
  for (const auto& entry : root.node) {
    const YamlField key{entry.first, path, root.key_name(entry.first)};
    const RobotType robot = robot_type_key(key);
    const YamlField row = root.child(key.key);
    if (!row.node.IsMap()) row.fail("expected a mapping task type -> value");
    std::array<bool, kTaskTypeCount> seen{};
    for (const auto& cell : row.node) {
      const std::string name = row.key_name(cell.first);
      const YamlField task_key{cell.first, path, row.key + "." + name};
      const auto task = task_type_from_string(name);
      if (!task) task_key.fail(fmt::format("unknown task type '{}'", name));
      const YamlField value{cell.second, path, task_key.key};
      table[static_cast<int>(robot)][static_cast<int>(*task)] = value.as_number_in(0.0, 1.0);
      seen[static_cast<int>(*task)] = true;
    }
    for (int t = 0; t < kTaskTypeCount; ++t) {
      if (!seen[t]) row.fail(fmt::format("missing task type '{}'", to_string(TaskType(t))));
    }
  }
  return table;
}

}  // namespace tcf
