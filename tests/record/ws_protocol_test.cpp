// The Foxglove WebSocket protocol's messages (dashboard/foxglove/ws_protocol.hpp) against the
// spec's layouts (foxglove/ws-protocol docs/spec.md), byte for byte.
#include "dashboard/foxglove/ws_protocol.hpp"

#include <gtest/gtest.h>

namespace tcf::dash::ws {
namespace {

TEST(WsProtocol, MessageFrameIsOpcodeSubscriptionTimeAndPayload) {
  const std::string frame = message_frame(0x04030201u, 0x0c0b0a0908070605ull, "xy");
  const std::string expected("\x01\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\x0cxy", 15);
  EXPECT_EQ(frame, expected);
}

TEST(WsProtocol, TimeFrameIsOpcodeAndTime) {
  // Step 12 at dt 0.1 s: 1.2 s = 1200000000 ns = 0x47868C00.
  const std::string expected("\x02\x00\x8c\x86\x47\x00\x00\x00\x00", 9);
  EXPECT_EQ(time_frame(1200000000ull), expected);
}

TEST(WsProtocol, ServerInfoHasTheTimeCapability) {
  const auto json = nlohmann::json::parse(server_info("tcf"));
  EXPECT_EQ(json["op"], "serverInfo");
  EXPECT_EQ(json["name"], "tcf");
  EXPECT_EQ(json["capabilities"], nlohmann::json::array({"time"}));
  EXPECT_TRUE(json["supportedEncodings"].is_array());
}

TEST(WsProtocol, AdvertiseListsEveryField) {
  const ChannelSpec tf{"/tf", "foxglove.FrameTransform", "jsonschema", "{}", "json"};
  const auto json = nlohmann::json::parse(advertise({7}, {&tf}));
  EXPECT_EQ(json["op"], "advertise");
  ASSERT_EQ(json["channels"].size(), 1u);
  const auto& c = json["channels"][0];
  EXPECT_EQ(c["id"], 7);
  EXPECT_EQ(c["topic"], "/tf");
  EXPECT_EQ(c["encoding"], "json");
  EXPECT_EQ(c["schemaName"], "foxglove.FrameTransform");
  EXPECT_EQ(c["schema"], "{}");
  EXPECT_EQ(c["schemaEncoding"], "jsonschema");
}

TEST(WsProtocol, ParsesSubscribeAndUnsubscribe) {
  const Request sub = parse_request(
      R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":1,"channelId":5}]})");
  EXPECT_EQ(sub.kind, Request::Kind::kSubscribe);
  ASSERT_EQ(sub.subscriptions.size(), 2u);
  EXPECT_EQ(sub.subscriptions[1], std::make_pair(1u, 5u));
  const Request unsub = parse_request(R"({"op":"unsubscribe","subscriptionIds":[1]})");
  EXPECT_EQ(unsub.kind, Request::Kind::kUnsubscribe);
  EXPECT_EQ(unsub.unsubscriptions, std::vector<std::uint32_t>{1});
  EXPECT_EQ(parse_request(R"({"op":"getParameters"})").kind, Request::Kind::kOther);
  EXPECT_ANY_THROW(parse_request("not json"));
}

}  // namespace
}  // namespace tcf::dash::ws
