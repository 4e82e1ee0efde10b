#pragma once
// Foxglove's well-known message types as json messages with jsonschema schemas
// (foxglove.FrameTransform, foxglove.SceneUpdate, foxglove.Log): the schemas list the
// fields TCF fills, with Foxglove's names and types (times as {sec, nsec}, enums as
// integers), so Foxglove's 3D and Log panels show them.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace tcf::dash::fox {

std::string frame_transform_schema();
std::string scene_update_schema();
std::string log_schema();

/// {sec, nsec} of a time in ns.
nlohmann::json time(std::uint64_t ns);
nlohmann::json vector3(double x, double y, double z);
/// Quaternion of a rotation by yaw about z.
nlohmann::json yaw_quaternion(double yaw_rad);
nlohmann::json pose(double x, double y, double z, double yaw_rad = 0.0);
nlohmann::json color(double r, double g, double b, double a = 1.0);

/// foxglove.FrameTransform parent -> child.
nlohmann::json frame_transform(std::uint64_t ns, const std::string& parent,
                               const std::string& child, double x, double y, double z,
                               double yaw_rad);
/// frame_transform(...).dump() written directly, the same bytes (keys sorted, numbers as
/// nlohmann writes them): the recorder writes one per robot and step, and building the json
/// tree cost most of the time of 1000 robots' transforms. Frame ids are plain names (r<id>,
/// world: nothing to escape).
std::string frame_transform_text(std::uint64_t ns, std::string_view parent, std::string_view child,
                                 double x, double y, double z, double yaw_rad);

/// foxglove.Log levels.
enum class LogLevel { kDebug = 1, kInfo = 2, kWarning = 3, kError = 4, kFatal = 5 };
nlohmann::json log(std::uint64_t ns, LogLevel level, const std::string& message,
                   const std::string& name);

/// foxglove.LinePrimitive types.
enum class LineType { kStrip = 0, kLoop = 1, kList = 2 };

}  // namespace tcf::dash::fox
