// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/node_endpoint.h"

namespace igmpc::runtime {

std::int64_t MessageCounts::totalPublished() const {
  std::int64_t total = 0;
  for (std::int64_t count : published) total += count;
  return total;
}

std::int64_t MessageCounts::totalReceived() const {
  std::int64_t total = 0;
  for (std::int64_t count : received) total += count;
  return total;
}

NodeEndpoint::NodeEndpoint(Transport& transport, MissionIds ids)
    : transport_(transport), validator_(std::move(ids)) {}

MessageCounts NodeEndpoint::counts() const {
  MessageCounts counts = counts_;
  counts.discovery = transport_.discoveryCounts();
  return counts;
}

NodeEndpoint::~NodeEndpoint() {
  for (SubscriptionId subscription : subscriptions_) transport_.unsubscribe(subscription);
}

void NodeEndpoint::subscribe(Topic topic, const SampleFilter& filter) {
  subscriptions_.push_back(transport_.subscribe(topic, filter, inbox_.handler()));
}

void NodeEndpoint::publish(const Sample& sample) {
  transport_.publish(sample);
  ++counts_.published[static_cast<int>(topicOf(sample))];
}

std::optional<Sample> NodeEndpoint::next(Clock::time_point until) {
  while (true) {
    std::optional<Sample> sample = inbox_.pop(until);
    if (!sample) return std::nullopt;
    ++counts_.received[static_cast<int>(topicOf(*sample))];
    if (validator_.accept(*sample, drops_)) return sample;
  }
}

DropCounters NodeEndpoint::drops() const {
  DropCounters all;
  all.add(drops_);
  all.add(transport_.drops());
  return all;
}

}  // namespace igmpc::runtime
