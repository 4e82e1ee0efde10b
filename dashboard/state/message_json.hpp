#pragma once
// JSON form of the dashboard's input messages (the re-plans of the final state, tests):
//   {"kind": "state", "msg": {"robot_id": 0, ...}}
// kinds: announce, state, sequence, task_status, mission_status, poi, truth, replan,
// request_reply, path. Field names are the IDL's.
#include <nlohmann/json.hpp>

#include "dashboard/state/messages.hpp"

namespace tcf::dash {

/// The kind name of a message ("state", "truth", ...).
const char* kind_of(const Message& message);

/// {"kind": ..., "msg": {...}}.
nlohmann::json to_json(const Message& message);

}  // namespace tcf::dash
