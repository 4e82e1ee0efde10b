#pragma once
// JSON form of the dashboard's input messages, as recordings store them (one a line):
//   {"kind": "state", "wall_s": 1.25, "msg": {"robot_id": 0, ...}}
// kinds: announce, state, sequence, task_status, mission_status, poi, truth, replan,
// request_reply, path. Field names are the IDL's.
#include <nlohmann/json.hpp>

#include "dashboard/state/messages.hpp"

namespace tcf::dash {

/// The kind name of a message ("state", "truth", ...).
const char* kind_of(const Message& message);

/// {"kind": ..., "msg": {...}}.
nlohmann::json to_json(const Message& message);

/// Inverse of to_json. Throws tcf::InputError "key: reason" on a missing or mistyped key or
/// an unknown kind.
Message message_from_json(const nlohmann::json& line);

}  // namespace tcf::dash
