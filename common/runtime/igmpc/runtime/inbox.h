// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>

#include "igmpc/core/clock.h"
#include "igmpc/runtime/samples.h"
#include "igmpc/runtime/transport.h"

namespace igmpc::runtime {

/// The queue between transport threads and a runtime's own thread: handlers only push, the
/// runtime pops, validates and acts, so the runtime's state is touched by one thread only.
class Inbox {
 public:
  void push(Sample sample);
  /// The oldest sample, waiting until `until` at most; nothing if none arrived by then.
  std::optional<Sample> pop(Clock::time_point until);
  /// A handler that pushes into this inbox (the inbox must outlive the subscription).
  SampleHandler handler();
  std::size_t size() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<Sample> samples_;
};

}  // namespace igmpc::runtime
