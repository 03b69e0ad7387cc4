// SPDX-License-Identifier: Apache-2.0
#include "igmpc/viewer/foxglove_protocol.h"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace igmpc::viewer {
namespace {

using nlohmann::json;

void appendLittleEndian(std::uint64_t value, int bytes, std::string& out) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

bool knownChannel(std::uint64_t id) {
  const auto& channels = foxgloveChannels();
  return std::any_of(channels.begin(), channels.end(), [&](const FoxgloveChannelInfo& channel) {
    return static_cast<std::uint64_t>(channel.id) == id;
  });
}

}  // namespace

std::string foxgloveServerInfo(const std::string& server_name) {
  return json{{"op", "serverInfo"},
              {"name", server_name},
              {"capabilities", json::array()},
              {"supportedEncodings", json::array()},
              {"metadata", json::object()}}
      .dump();
}

std::string foxgloveAdvertise() {
  json channels = json::array();
  for (const FoxgloveChannelInfo& channel : foxgloveChannels()) {
    channels.push_back({{"id", static_cast<std::uint32_t>(channel.id)},
                        {"topic", channel.topic},
                        {"encoding", "json"},
                        {"schemaName", channel.schema_name},
                        {"schema", channel.schema},
                        {"schemaEncoding", "jsonschema"}});
  }
  return json{{"op", "advertise"}, {"channels", channels}}.dump();
}

std::string foxgloveStatus(int level, const std::string& message) {
  return json{{"op", "status"}, {"level", level}, {"message", message}}.dump();
}

std::string foxgloveMessageData(std::uint32_t subscription_id, std::uint64_t timestamp_ns,
                                std::string_view payload) {
  std::string frame;
  frame.reserve(1 + 4 + 8 + payload.size());
  frame.push_back(static_cast<char>(0x01));
  appendLittleEndian(subscription_id, 4, frame);
  appendLittleEndian(timestamp_ns, 8, frame);
  frame.append(payload);
  return frame;
}

std::string FoxgloveSubscriptions::handleClientMessage(std::string_view text) {
  const json message = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (message.is_discarded() || !message.is_object()) {
    return "foxglove: a client message is not a JSON object";
  }
  const auto op = message.find("op");
  if (op == message.end() || !op->is_string()) {
    return "foxglove: a client message has no string field \"op\"";
  }
  if (*op == "subscribe") {
    const auto subscriptions = message.find("subscriptions");
    if (subscriptions == message.end() || !subscriptions->is_array()) {
      return "foxglove: subscribe: field \"subscriptions\" must be an array";
    }
    for (const json& subscription : *subscriptions) {
      if (!subscription.is_object() || !subscription.contains("id") ||
          !subscription["id"].is_number_unsigned() || !subscription.contains("channelId") ||
          !subscription["channelId"].is_number_unsigned()) {
        return "foxglove: subscribe: each subscription needs unsigned integers \"id\" and "
               "\"channelId\"";
      }
      const std::uint64_t channel = subscription["channelId"];
      if (!knownChannel(channel)) {
        return "foxglove: subscribe: unknown channelId " + std::to_string(channel);
      }
      channel_of_[subscription["id"].get<std::uint32_t>()] = static_cast<FoxgloveChannel>(channel);
    }
    return {};
  }
  if (*op == "unsubscribe") {
    const auto ids = message.find("subscriptionIds");
    if (ids == message.end() || !ids->is_array()) {
      return "foxglove: unsubscribe: field \"subscriptionIds\" must be an array";
    }
    for (const json& id : *ids) {
      if (!id.is_number_unsigned()) {
        return "foxglove: unsubscribe: \"subscriptionIds\" must hold unsigned integers";
      }
      channel_of_.erase(id.get<std::uint32_t>());
    }
    return {};
  }
  return "foxglove: unsupported op \"" + op->get<std::string>() +
         "\" (this server has no "
         "capabilities beyond subscribe and unsubscribe)";
}

std::vector<std::uint32_t> FoxgloveSubscriptions::subscribers(FoxgloveChannel channel) const {
  std::vector<std::uint32_t> ids;
  for (const auto& [id, subscribed] : channel_of_) {
    if (subscribed == channel) ids.push_back(id);
  }
  return ids;
}

}  // namespace igmpc::viewer
