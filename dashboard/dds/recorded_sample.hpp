#pragma once
// A recorded raw DDS sample (an MCAP `cdr` channel whose ros2idl schema is a TCF IDL type,
// as `dashboard --record` writes them) back to the dashboard's plain message: decoded with
// Cyclone (cdr.hpp), checked as a live sample is (common/dds/sample_check.hpp), converted
// (convert.hpp). `dashboard --replay FILE.mcap` feeds these to the same state and views.
#include <optional>
#include <string_view>

#include "dashboard/state/messages.hpp"

namespace tcf::dash {

/// The message of `cdr`, a sample of the schema `schema` ("tcf/msg/RobotState");
/// nullopt when the dashboard does not read that type (camera images, Foxglove views).
/// Throws std::invalid_argument with the reason when the bytes are not a valid sample.
std::optional<Message> decode_recorded(std::string_view schema, std::string_view cdr);

}  // namespace tcf::dash
