// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/in_process_transport.h"

#include <exception>

#include "igmpc/logging.h"

namespace igmpc::runtime {

InProcessTransport::InProcessTransport(std::size_t history_depth) : history_depth_(history_depth) {}

void InProcessTransport::publish(const Sample& sample) {
  const int topic = static_cast<int>(topicOf(sample));
  const std::lock_guard lock(mutex_);
  ++published_[topic];
  if (history_depth_ > 0) {
    history_[topic].push_back(sample);
    if (history_[topic].size() > history_depth_) history_[topic].pop_front();
  }
  // Copy: a handler may subscribe while we iterate.
  const std::vector<Subscriber> subscribers = subscribers_[topic];
  for (const Subscriber& subscriber : subscribers) deliver(subscriber.handler, sample);
}

SubscriptionId InProcessTransport::subscribe(Topic topic, SampleHandler handler) {
  const std::lock_guard lock(mutex_);
  const int index = static_cast<int>(topic);
  const SubscriptionId id = next_id_++;
  subscribers_[index].push_back({id, handler});
  const std::deque<Sample> history = history_[index];
  for (const Sample& sample : history) deliver(handler, sample);
  return id;
}

void InProcessTransport::unsubscribe(SubscriptionId subscription) {
  // Deliveries hold the mutex: once we have it, no handler runs.
  const std::lock_guard lock(mutex_);
  for (std::vector<Subscriber>& subscribers : subscribers_) {
    std::erase_if(subscribers,
                  [&](const Subscriber& subscriber) { return subscriber.id == subscription; });
  }
}

std::size_t InProcessTransport::published(Topic topic) const {
  const std::lock_guard lock(mutex_);
  return published_[static_cast<int>(topic)];
}

void InProcessTransport::deliver(const SampleHandler& handler, const Sample& sample) {
  try {
    handler(sample);
  } catch (const std::exception& error) {
    drops_.record(topicOf(sample), DropReason::kHandlerError);
    log()->error("{} handler threw: {}", topicShortName(topicOf(sample)), error.what());
  } catch (...) {
    drops_.record(topicOf(sample), DropReason::kHandlerError);
    log()->error("{} handler threw a non-standard exception", topicShortName(topicOf(sample)));
  }
}

}  // namespace igmpc::runtime
