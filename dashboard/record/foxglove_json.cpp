#include "dashboard/record/foxglove_json.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace tcf::dash::fox {
namespace {

using nlohmann::json;

json number() { return {{"type", "number"}}; }
json integer(int min, int max) { return {{"type", "integer"}, {"minimum", min}, {"maximum", max}}; }
json string() { return {{"type", "string"}}; }
json boolean() { return {{"type", "boolean"}}; }
json array(const json& items) { return {{"type", "array"}, {"items", items}}; }
json any_object() { return {{"type", "object"}}; }

json object(const json& properties) {
  json required = json::array();
  for (const auto& [key, value] : properties.items()) required.push_back(key);
  return {{"type", "object"}, {"properties", properties}, {"required", required}};
}

json time_schema() {
  return object({{"sec", integer(0, 2147483647)}, {"nsec", integer(0, 999999999)}});
}
json vector3_schema() { return object({{"x", number()}, {"y", number()}, {"z", number()}}); }
json quaternion_schema() {
  return object({{"x", number()}, {"y", number()}, {"z", number()}, {"w", number()}});
}
json pose_schema() {
  return object({{"position", vector3_schema()}, {"orientation", quaternion_schema()}});
}
json color_schema() {
  return object({{"r", number()}, {"g", number()}, {"b", number()}, {"a", number()}});
}

json titled(json schema, const std::string& title) {
  schema["title"] = title;
  schema["$schema"] = "http://json-schema.org/draft-07/schema#";
  return schema;
}

json cube_schema() {
  return object({{"pose", pose_schema()}, {"size", vector3_schema()}, {"color", color_schema()}});
}

json line_schema() {
  return object({{"type", integer(0, 2)},
                 {"pose", pose_schema()},
                 {"thickness", number()},
                 {"scale_invariant", boolean()},
                 {"points", array(vector3_schema())},
                 {"color", color_schema()},
                 {"colors", array(color_schema())},
                 {"indices", array(integer(0, 2147483647))}});
}

json text_schema() {
  return object({{"pose", pose_schema()},
                 {"billboard", boolean()},
                 {"font_size", number()},
                 {"scale_invariant", boolean()},
                 {"color", color_schema()},
                 {"text", string()}});
}

json entity_schema() {
  return object({{"timestamp", time_schema()},
                 {"frame_id", string()},
                 {"id", string()},
                 {"lifetime", time_schema()},
                 {"frame_locked", boolean()},
                 {"metadata", array(object({{"key", string()}, {"value", string()}}))},
                 {"arrows", array(any_object())},
                 {"cubes", array(cube_schema())},
                 {"spheres", array(cube_schema())},
                 {"cylinders", array(any_object())},
                 {"lines", array(line_schema())},
                 {"triangles", array(any_object())},
                 {"texts", array(text_schema())},
                 {"models", array(any_object())}});
}

}  // namespace

std::string frame_transform_schema() {
  return titled(object({{"timestamp", time_schema()},
                        {"parent_frame_id", string()},
                        {"child_frame_id", string()},
                        {"translation", vector3_schema()},
                        {"rotation", quaternion_schema()}}),
                "foxglove.FrameTransform")
      .dump();
}

std::string scene_update_schema() {
  const json deletion =
      object({{"timestamp", time_schema()}, {"type", integer(0, 1)}, {"id", string()}});
  return titled(object({{"deletions", array(deletion)}, {"entities", array(entity_schema())}}),
                "foxglove.SceneUpdate")
      .dump();
}

std::string log_schema() {
  return titled(object({{"timestamp", time_schema()},
                        {"level", integer(0, 5)},
                        {"message", string()},
                        {"name", string()},
                        {"file", string()},
                        {"line", integer(0, 2147483647)}}),
                "foxglove.Log")
      .dump();
}

json time(std::uint64_t ns) { return {{"sec", ns / 1000000000u}, {"nsec", ns % 1000000000u}}; }

json vector3(double x, double y, double z) { return {{"x", x}, {"y", y}, {"z", z}}; }

json yaw_quaternion(double yaw_rad) {
  return {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(yaw_rad / 2)}, {"w", std::cos(yaw_rad / 2)}};
}

json pose(double x, double y, double z, double yaw_rad) {
  return {{"position", vector3(x, y, z)}, {"orientation", yaw_quaternion(yaw_rad)}};
}

json color(double r, double g, double b, double a) {
  return {{"r", r}, {"g", g}, {"b", b}, {"a", a}};
}

json frame_transform(std::uint64_t ns, const std::string& parent, const std::string& child,
                     double x, double y, double z, double yaw_rad) {
  return {{"timestamp", time(ns)},
          {"parent_frame_id", parent},
          {"child_frame_id", child},
          {"translation", vector3(x, y, z)},
          {"rotation", yaw_quaternion(yaw_rad)}};
}

namespace {

/// A double as nlohmann's serializer writes it (its own shortest round-trip Grisu2
/// formatting: "0.0", "1.5", "1e-05"; null when not finite).
void append_number(std::string& out, double value) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  std::array<char, 64> buffer{};
  char* end = nlohmann::detail::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), static_cast<std::size_t>(end - buffer.data()));
}

/// A JSON string; names with characters to escape go through nlohmann.
void append_string(std::string& out, std::string_view s) {
  const bool plain = std::all_of(s.begin(), s.end(), [](char c) {
    return c != '"' && c != '\\' && static_cast<unsigned char>(c) >= 0x20;
  });
  if (plain) {
    out += '"';
    out += s;
    out += '"';
  } else {
    out += json(std::string(s)).dump();
  }
}

}  // namespace

std::string frame_transform_text(std::uint64_t ns, std::string_view parent, std::string_view child,
                                 double x, double y, double z, double yaw_rad) {
  std::string out;
  out.reserve(224);
  out += "{\"child_frame_id\":";
  append_string(out, child);
  out += ",\"parent_frame_id\":";
  append_string(out, parent);
  out += ",\"rotation\":{\"w\":";
  append_number(out, std::cos(yaw_rad / 2));
  out += ",\"x\":0.0,\"y\":0.0,\"z\":";
  append_number(out, std::sin(yaw_rad / 2));
  out += "},\"timestamp\":{\"nsec\":";
  out += std::to_string(ns % 1000000000u);
  out += ",\"sec\":";
  out += std::to_string(ns / 1000000000u);
  out += "},\"translation\":{\"x\":";
  append_number(out, x);
  out += ",\"y\":";
  append_number(out, y);
  out += ",\"z\":";
  append_number(out, z);
  out += "}}";
  return out;
}

json log(std::uint64_t ns, LogLevel level, const std::string& message, const std::string& name) {
  return {{"timestamp", time(ns)},
          {"level", static_cast<int>(level)},
          {"message", message},
          {"name", name},
          {"file", ""},
          {"line", 0}};
}

}  // namespace tcf::dash::fox
