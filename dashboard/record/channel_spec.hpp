#pragma once
// What a Foxglove channel is (MCAP file and WebSocket alike): its topic, schema and message
// encoding. Plain C++17: the WebSocket transport (websocketpp) compiles as C++17.
#include <string>

namespace tcf::dash {

struct ChannelSpec {
  std::string topic, schema_name, schema_encoding, schema_data, message_encoding;
};

}  // namespace tcf::dash
