// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "igmpc/runtime/drop_counters.h"
#include "igmpc/runtime/inbox.h"
#include "igmpc/runtime/sample_validator.h"
#include "igmpc/runtime/transport.h"

namespace igmpc::runtime {

/// How long a node's loop waits in NodeEndpoint::next() before it looks at its stop signal and
/// its deadlines again.
inline constexpr auto kPollPeriod = std::chrono::milliseconds(100);

/// Samples sent and received per topic, for the runtime reports and the scale test.
struct MessageCounts {
  std::array<std::int64_t, kTopicCount> published{};
  std::array<std::int64_t, kTopicCount> received{};
  /// What discovery did (Transport::discoveryCounts).
  DiscoveryCounts discovery;

  std::int64_t totalPublished() const;
  std::int64_t totalReceived() const;
};

/// One runtime's side of the transport: what it subscribed to arrives in its inbox; next()
/// returns the next sample that passes the validator (others are counted and logged, never
/// returned), and publish() counts what it sends. Used from the runtime's own thread.
class NodeEndpoint {
 public:
  NodeEndpoint(Transport& transport, MissionIds ids);
  NodeEndpoint(const NodeEndpoint&) = delete;
  NodeEndpoint& operator=(const NodeEndpoint&) = delete;
  /// Ends the subscriptions first: no transport thread touches the inbox afterwards.
  ~NodeEndpoint();

  /// Subscribes to the samples of `topic` that `filter` accepts (all by default).
  void subscribe(Topic topic, const SampleFilter& filter = {});
  void advertise(Topic topic) { transport_.advertise(topic); }
  void publish(const Sample& sample);

  /// The next valid sample, waiting until `until` at most.
  std::optional<Sample> next(Clock::time_point until);

  SampleValidator& validator() { return validator_; }
  const SampleValidator& validator() const { return validator_; }
  /// Drops by the validator here and by the transport (wire checks, handler errors).
  DropCounters drops() const;
  /// What this runtime sent and received, and the peers its transport dropped.
  MessageCounts counts() const;
  Transport& transport() { return transport_; }

 private:
  Transport& transport_;
  SampleValidator validator_;
  Inbox inbox_;
  std::vector<SubscriptionId> subscriptions_;
  DropCounters drops_;
  MessageCounts counts_;
};

}  // namespace igmpc::runtime
