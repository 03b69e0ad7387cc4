#pragma once

#include <chrono>
#include <cstdint>
#include <functional>

#include "igmpc/dds/drop_counters.h"
#include "igmpc/dds/samples.h"

namespace igmpc::dds {

/// Called for every sample of a subscribed topic, on a transport thread. Exceptions it throws
/// are caught, logged and counted (kHandlerError): they never reach the middleware.
using SampleHandler = std::function<void(const Sample&)>;

/// Names one subscription, to end it.
using SubscriptionId = std::uint64_t;

/// Publish/subscribe per topic, as Drake's DrakeLcmInterface: the runtimes talk only to this
/// interface, so they run over Fast DDS (FastDdsTransport) or in one process for tests
/// (InProcessTransport). Implementations are thread-safe.
class Transport {
 public:
  Transport() = default;
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;
  virtual ~Transport() = default;

  /// Creates the writer of `topic` now, so readers can match before the first sample.
  virtual void advertise(Topic topic) = 0;

  /// Sends `sample` on its topic. Throws InvalidArgument if it exceeds the wire bounds.
  virtual void publish(const Sample& sample) = 0;

  /// Delivers every later sample of `topic` (and, where the topic keeps history, earlier ones)
  /// to `handler`. Samples that fail the wire checks (sizes) are dropped and counted first.
  virtual SubscriptionId subscribe(Topic topic, SampleHandler handler) = 0;

  /// Ends a subscription: when this returns, its handler is not running and never runs again,
  /// so whatever the handler uses may be destroyed.
  virtual void unsubscribe(SubscriptionId subscription) = 0;

  /// Waits until every matched reader acknowledged what this process published, at most
  /// `timeout`. True if everything was acknowledged.
  virtual bool flush(std::chrono::milliseconds timeout) = 0;

  /// Samples dropped by this transport (malformed on the wire, or the handler threw).
  virtual const DropCounters& drops() const = 0;

  /// Peers the middleware dropped because they were silent past its lease (hung, partitioned or
  /// killed), since the start; each must be discovered again to be heard. 0 where there is no
  /// discovery.
  virtual std::int64_t participantsDropped() const { return 0; }

  /// Leaves the domain and joins it again with the same writers and subscriptions, as a new
  /// participant that every peer discovers (and, with security, authenticates) afresh: for a
  /// process that does not hear a peer it needs at start-up. What was published before is not
  /// sent again. No-op where there is no discovery.
  virtual void rejoin() {}
};

}  // namespace igmpc::dds
