#include "dashboard/foxglove/ws_protocol.hpp"

namespace tcf::dash::ws {
namespace {

void put_le(std::string& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

}  // namespace

std::string server_info(const std::string& name) {
  return nlohmann::json{{"op", "serverInfo"},
                        {"name", name},
                        {"capabilities", {"time"}},
                        {"supportedEncodings", nlohmann::json::array()},
                        {"metadata", nlohmann::json::object()}}
      .dump();
}

std::string advertise(const std::vector<std::uint32_t>& ids,
                      const std::vector<const ChannelSpec*>& specs) {
  nlohmann::json channels = nlohmann::json::array();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const ChannelSpec& s = *specs[i];
    channels.push_back({{"id", ids[i]},
                        {"topic", s.topic},
                        {"encoding", s.message_encoding},
                        {"schemaName", s.schema_name},
                        {"schema", s.schema_data},
                        {"schemaEncoding", s.schema_encoding}});
  }
  return nlohmann::json{{"op", "advertise"}, {"channels", channels}}.dump();
}

std::string message_frame(std::uint32_t subscription_id, std::uint64_t log_time_ns,
                          const std::string& payload) {
  std::string frame;
  frame.reserve(13 + payload.size());
  frame.push_back(static_cast<char>(kMessageData));
  put_le(frame, subscription_id, 4);
  put_le(frame, log_time_ns, 8);
  frame += payload;
  return frame;
}

std::string time_frame(std::uint64_t time_ns) {
  std::string frame(1, static_cast<char>(kTime));
  put_le(frame, time_ns, 8);
  return frame;
}

Request parse_request(const std::string& text) {
  const auto json = nlohmann::json::parse(text);
  Request request;
  const std::string op = json.at("op").get<std::string>();
  if (op == "subscribe") {
    request.kind = Request::Kind::kSubscribe;
    for (const auto& s : json.at("subscriptions")) {
      request.subscriptions.emplace_back(s.at("id").get<std::uint32_t>(),
                                         s.at("channelId").get<std::uint32_t>());
    }
  } else if (op == "unsubscribe") {
    request.kind = Request::Kind::kUnsubscribe;
    request.unsubscriptions = json.at("subscriptionIds").get<std::vector<std::uint32_t>>();
  }
  return request;
}

}  // namespace tcf::dash::ws
