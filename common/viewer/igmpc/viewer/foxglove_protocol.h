// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "igmpc/viewer/foxglove_channels.h"

namespace igmpc::viewer {

/// The WebSocket subprotocol of the Foxglove WebSocket protocol, version 1
/// (github.com/foxglove/ws-protocol, docs/spec.md).
inline constexpr std::string_view kFoxgloveSubprotocol = "foxglove.websocket.v1";

/// The server's text messages: serverInfo (no capabilities, JSON encoding only) and advertise
/// (every channel of foxgloveChannels() with its JSON Schema).
std::string foxgloveServerInfo(const std::string& server_name);
std::string foxgloveAdvertise();
/// A status message ({"op": "status", "level": 0 info, 1 warning, 2 error, "message"}).
std::string foxgloveStatus(int level, const std::string& message);

/// A binary Message Data frame: opcode 0x01, the subscription id (uint32, little-endian), the
/// receive time (uint64 nanoseconds, little-endian), then the payload.
std::string foxgloveMessageData(std::uint32_t subscription_id, std::uint64_t timestamp_ns,
                                std::string_view payload);

/// One client's subscriptions, from its subscribe and unsubscribe messages. Not thread-safe.
class FoxgloveSubscriptions {
 public:
  /// Applies one text message of the client. Returns an empty string if it was understood,
  /// otherwise why not (a status message to send back): not JSON, an unknown op, an unknown
  /// channel, a malformed field.
  std::string handleClientMessage(std::string_view text);
  /// The client's subscription ids to `channel` (usually none or one).
  std::vector<std::uint32_t> subscribers(FoxgloveChannel channel) const;
  std::size_t size() const { return channel_of_.size(); }

 private:
  std::map<std::uint32_t, FoxgloveChannel> channel_of_;  // subscription id -> channel
};

}  // namespace igmpc::viewer
