// SPDX-License-Identifier: Apache-2.0
#include "igmpc/viewer/foxglove_protocol.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

namespace igmpc::viewer {
namespace {

using nlohmann::json;

TEST(FoxgloveProtocol, MessageDataFrameIsOpcodeIdTimestampPayloadLittleEndian) {
  const std::string frame = foxgloveMessageData(0x04030201u, 0x0c0b0a0908070605ull, "{}");
  ASSERT_EQ(frame.size(), 1u + 4u + 8u + 2u);
  const std::string expected("\x01\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\x0c{}", 15);
  EXPECT_EQ(frame, expected);
}

TEST(FoxgloveProtocol, AdvertiseNamesEveryChannelWithAParsableJsonSchema) {
  const json advertise = json::parse(foxgloveAdvertise());
  EXPECT_EQ(advertise["op"], "advertise");
  ASSERT_EQ(advertise["channels"].size(), foxgloveChannels().size());
  std::set<std::string> topics;
  for (const json& channel : advertise["channels"]) {
    EXPECT_EQ(channel["encoding"], "json");
    EXPECT_EQ(channel["schemaEncoding"], "jsonschema");
    const json schema = json::parse(channel["schema"].get<std::string>());
    EXPECT_EQ(schema["type"], "object") << channel["topic"];
    EXPECT_FALSE(schema["required"].empty()) << channel["topic"];
    topics.insert(channel["topic"]);
  }
  EXPECT_TRUE(topics.contains("/igmpc/uav_poses"));
  EXPECT_TRUE(topics.contains("/igmpc/target_estimates"));
  // The 3D panel draws a channel by its schema name.
  const auto scene =
      std::find_if(advertise["channels"].begin(), advertise["channels"].end(),
                   [](const json& channel) { return channel["topic"] == "/igmpc/scene"; });
  ASSERT_NE(scene, advertise["channels"].end());
  EXPECT_EQ((*scene)["schemaName"], "foxglove.SceneUpdate");
}

TEST(FoxgloveProtocol, ServerInfoHasTheFieldsTheSpecRequires) {
  const json info = json::parse(foxgloveServerInfo("igmpc-viewer"));
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["name"], "igmpc-viewer");
  EXPECT_TRUE(info["capabilities"].is_array());
}

TEST(FoxgloveSubscriptions, SubscribeAndUnsubscribeRouteChannelsToSubscriptionIds) {
  FoxgloveSubscriptions subscriptions;
  EXPECT_EQ(
      subscriptions.handleClientMessage(
          R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":1},{"id":7,"channelId":2}]})"),
      "");
  EXPECT_EQ(subscriptions.subscribers(FoxgloveChannel::kUavPoses), std::vector<std::uint32_t>{0});
  EXPECT_EQ(subscriptions.subscribers(FoxgloveChannel::kTargetEstimates),
            std::vector<std::uint32_t>{7});
  EXPECT_TRUE(subscriptions.subscribers(FoxgloveChannel::kHealth).empty());
  EXPECT_EQ(subscriptions.handleClientMessage(R"({"op":"unsubscribe","subscriptionIds":[0]})"), "");
  EXPECT_TRUE(subscriptions.subscribers(FoxgloveChannel::kUavPoses).empty());
  EXPECT_EQ(subscriptions.size(), 1u);
}

TEST(FoxgloveSubscriptions, MalformedMessagesAreRefusedWithTheFieldNamed) {
  FoxgloveSubscriptions subscriptions;
  EXPECT_NE(subscriptions.handleClientMessage("not json").find("not a JSON object"),
            std::string::npos);
  EXPECT_NE(subscriptions.handleClientMessage(R"({"op":"subscribe"})").find("\"subscriptions\""),
            std::string::npos);
  EXPECT_NE(
      subscriptions
          .handleClientMessage(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":99}]})")
          .find("unknown channelId 99"),
      std::string::npos);
  EXPECT_NE(subscriptions.handleClientMessage(R"({"op":"advertise"})").find("unsupported op"),
            std::string::npos);
  EXPECT_EQ(subscriptions.size(), 0u);
}

}  // namespace
}  // namespace igmpc::viewer
