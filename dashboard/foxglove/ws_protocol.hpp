#pragma once
// The Foxglove WebSocket protocol, foxglove.websocket.v1 (github.com/foxglove/ws-protocol,
// docs/spec.md): the server's JSON messages and its binary frames, without any socket.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dashboard/record/channel_spec.hpp"

namespace tcf::dash::ws {

inline constexpr const char* kSubprotocol = "foxglove.websocket.v1";
inline constexpr std::uint8_t kMessageData = 0x01;
inline constexpr std::uint8_t kTime = 0x02;

/// {"op":"serverInfo"}: the "time" capability (the server sends the sim clock).
std::string server_info(const std::string& name);
/// {"op":"advertise"} of one channel per spec, with ids `ids` (same length).
std::string advertise(const std::vector<std::uint32_t>& ids,
                      const std::vector<const ChannelSpec*>& specs);
/// Binary Message Data: opcode 0x01, subscription id u32 LE, log time u64 LE ns, payload.
std::string message_frame(std::uint32_t subscription_id, std::uint64_t log_time_ns,
                          const std::string& payload);
/// Binary Time: opcode 0x02, time u64 LE ns.
std::string time_frame(std::uint64_t time_ns);

/// A client's request, parsed; kind kOther for ops the server does not take.
struct Request {
  enum class Kind { kSubscribe, kUnsubscribe, kOther } kind = Kind::kOther;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> subscriptions;  // (id, channel id)
  std::vector<std::uint32_t> unsubscriptions;                          // subscription ids
};
/// Throws std::exception (nlohmann) on text that is not the protocol's JSON.
Request parse_request(const std::string& text);

}  // namespace tcf::dash::ws
