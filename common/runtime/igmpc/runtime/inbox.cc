// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/inbox.h"

namespace igmpc::runtime {

void Inbox::push(Sample sample) {
  {
    const std::lock_guard lock(mutex_);
    samples_.push_back(std::move(sample));
  }
  arrived_.notify_one();
}

std::optional<Sample> Inbox::pop(Clock::time_point until) {
  std::unique_lock lock(mutex_);
  if (!arrived_.wait_until(lock, until, [this] { return !samples_.empty(); })) return std::nullopt;
  Sample sample = std::move(samples_.front());
  samples_.pop_front();
  return sample;
}

SampleHandler Inbox::handler() {
  return [this](const Sample& sample) { push(sample); };
}

std::size_t Inbox::size() const {
  const std::lock_guard lock(mutex_);
  return samples_.size();
}

}  // namespace igmpc::runtime
