// SPDX-License-Identifier: Apache-2.0
#include "igmpc/viewer/viewer_subscription.h"

namespace igmpc::viewer {

ViewerSubscription::ViewerSubscription(runtime::Transport& transport, runtime::Inbox& inbox)
    : transport_(transport) {
  for (runtime::Topic topic : kTopics) {
    subscriptions_.push_back(transport_.subscribe(topic, inbox.handler()));
  }
}

ViewerSubscription::~ViewerSubscription() {
  for (runtime::SubscriptionId subscription : subscriptions_) transport_.unsubscribe(subscription);
}

}  // namespace igmpc::viewer
