// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "igmpc/core/error.h"
#include "igmpc/runtime/drop_counters.h"
#include "igmpc/runtime/sample_filter.h"
#include "igmpc/runtime/samples.h"

namespace igmpc::runtime {

/// Called for every sample of a subscribed topic, on a transport thread. Exceptions it throws
/// are caught, logged and counted (kHandlerError): they never reach the middleware.
using SampleHandler = std::function<void(const Sample&)>;

/// What discovery did to one process, for its run record.
struct DiscoveryCounts {
  /// Peers the middleware dropped because they were silent past its lease (hung, partitioned or
  /// killed); each must be discovered again to be heard.
  std::int64_t participants_dropped = 0;
  /// Times this process found itself stalled (stopped, starved) for longer than its own lease and
  /// rejoined as a new participant: its peers had dropped it.
  std::int64_t stall_rejoins = 0;
  /// Samples of the durable keep-all topics written again by the writers of a rejoin.
  std::int64_t republished = 0;
};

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
  /// The same, for the samples `filter` accepts only. Throws InvalidArgument if `filter` names a
  /// robot and the samples of `topic` name none. The middleware filters where it can
  /// (FastDdsTransport: a content-filtered topic); this default filters before the handler, so
  /// the handler never sees another robot's sample either way.
  virtual SubscriptionId subscribe(Topic topic, const SampleFilter& filter, SampleHandler handler) {
    checkFilter(topic, filter);
    if (filter.acceptsEverything()) return subscribe(topic, std::move(handler));
    return subscribe(topic, [filter, handler = std::move(handler)](const Sample& sample) {
      if (filter.accepts(sample)) handler(sample);
    });
  }

  /// Ends a subscription: when this returns, its handler is not running and never runs again,
  /// so whatever the handler uses may be destroyed.
  virtual void unsubscribe(SubscriptionId subscription) = 0;

  /// Waits until every matched reader acknowledged what this process published, at most
  /// `timeout`. True if everything was acknowledged.
  virtual bool flush(std::chrono::milliseconds timeout) = 0;

  /// Samples dropped by this transport (malformed on the wire, or the handler threw).
  virtual const DropCounters& drops() const = 0;

  /// What discovery did to this process since the start. All zero where there is none.
  virtual DiscoveryCounts discoveryCounts() const { return {}; }

  /// Writers (of any process on the domain) that every reader of `topic` this process made has
  /// matched: the fewest any of them has. None where there is no discovery (every sample is
  /// delivered to every subscription at once) or the process reads no `topic`.
  virtual std::optional<int> matchedWriters(Topic /*topic*/) const { return std::nullopt; }

  /// Leaves the domain and joins it again with the same writers and subscriptions, as a new
  /// participant (new ports) that every peer discovers (and, with security, authenticates)
  /// afresh: for a process that does not hear a peer it needs at start-up, or that was stalled
  /// past its lease. The history of the durable keep-all topics (contributions, detections, step
  /// reports) is written again by the new writers, so a peer that joins later still reads all of
  /// it; what else was published before is not sent again. No-op where there is no discovery.
  virtual void rejoin() {}

 protected:
  /// Throws InvalidArgument if `filter` names a robot and the samples of `topic` name none.
  static void checkFilter(Topic topic, const SampleFilter& filter) {
    if (filter.robot && !topicNamesRobots(topic)) {
      throw InvalidArgument("Transport: a robot filter on " + std::string(topicName(topic)) +
                            ", whose samples name no robot");
    }
  }
};

}  // namespace igmpc::runtime
