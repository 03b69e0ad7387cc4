// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <cstddef>
#include <deque>
#include <mutex>
#include <vector>

#include "igmpc/runtime/transport.h"

namespace igmpc::runtime {

/// The in-memory twin of FastDdsTransport (as Drake's DrakeLcm with an in-memory URL): one object
/// shared by every node of a test, delivering each sample synchronously on the publisher's
/// thread, in publication order, to every subscriber of its topic. It keeps the last
/// `history_depth` samples of each topic and replays them to a late subscriber, as the
/// TRANSIENT_LOCAL topics of the Fast DDS profiles do.
class InProcessTransport final : public Transport {
 public:
  explicit InProcessTransport(std::size_t history_depth = 1'000'000);

  void advertise(Topic) override {}
  void publish(const Sample& sample) override;
  using Transport::subscribe;  // and, filtering before the handler, with a SampleFilter
  SubscriptionId subscribe(Topic topic, SampleHandler handler) override;
  void unsubscribe(SubscriptionId subscription) override;
  bool flush(std::chrono::milliseconds) override { return true; }
  const DropCounters& drops() const override { return drops_; }

  /// Samples published on `topic` so far.
  std::size_t published(Topic topic) const;

 private:
  void deliver(const SampleHandler& handler, const Sample& sample);

  std::size_t history_depth_;
  // Held while delivering, so every subscriber sees one global order; recursive because a
  // handler may publish.
  mutable std::recursive_mutex mutex_;
  struct Subscriber {
    SubscriptionId id = 0;
    SampleHandler handler;
  };
  std::array<std::vector<Subscriber>, kTopicCount> subscribers_;
  SubscriptionId next_id_ = 1;
  std::array<std::deque<Sample>, kTopicCount> history_;
  std::array<std::size_t, kTopicCount> published_{};
  DropCounters drops_;
};

}  // namespace igmpc::runtime
