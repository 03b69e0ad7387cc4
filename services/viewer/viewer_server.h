// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "igmpc/viewer/foxglove_channels.h"

namespace igmpc::viewer {

/// Where and how the viewer serves.
struct ViewerServerOptions {
  std::string address = "127.0.0.1";  ///< The address to listen on (local only by default).
  int port = 8765;                    ///< TCP port; 0: any free port (port() says which).
  /// A client whose unsent messages exceed this many is disconnected: a slow browser must not
  /// make the viewer hold a mission's worth of messages.
  std::size_t max_queued_messages = 4096;
};

/// The viewer's HTTP and WebSocket server (Boost.Beast), on one port and its own thread:
///   GET /             the page (index.html), GET /viewer.js its script, GET /snapshot.json the
///                     newest snapshot;
///   WebSocket /ws     the page's updates: the newest snapshot on connect, then each new one;
///   WebSocket with subprotocol foxglove.websocket.v1 (any path): the Foxglove WebSocket
///                     protocol: serverInfo, advertise, subscribe/unsubscribe, binary message
///                     frames of the channels of foxgloveChannels().
/// Every method is thread-safe and returns at once (the work is posted to the server's thread).
class ViewerServer {
 public:
  /// Listens at once; throws std::runtime_error naming the address and port if it cannot.
  explicit ViewerServer(const ViewerServerOptions& options);
  ~ViewerServer();
  ViewerServer(const ViewerServer&) = delete;
  ViewerServer& operator=(const ViewerServer&) = delete;

  /// The port listened on.
  int port() const;
  /// Replaces the newest snapshot (snapshotJson as text) and sends it to every page.
  void publishSnapshot(std::string snapshot);
  /// Sends `payload` (JSON text) on `channel` to every Foxglove client subscribed to it, stamped
  /// `timestamp_ns` (nanoseconds since the Unix epoch).
  void publishFoxglove(FoxgloveChannel channel, std::string payload, std::uint64_t timestamp_ns);
  /// Pages and Foxglove clients connected now.
  int clients() const;
  /// Of those, the ones that receive updates: pages, and Foxglove clients with a subscription.
  int listeners() const;
  /// A Foxglove client is subscribed to `channel` now.
  bool subscribed(FoxgloveChannel channel) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace igmpc::viewer
