// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/drop_counters.h"

namespace igmpc::runtime {

std::string_view dropReasonName(DropReason reason) {
  switch (reason) {
    case DropReason::kWrongSize:
      return "wrong_size";
    case DropReason::kNonFinite:
      return "non_finite";
    case DropReason::kUnknownId:
      return "unknown_id";
    case DropReason::kStaleStep:
      return "stale_step";
    case DropReason::kInconsistent:
      return "inconsistent";
    case DropReason::kDuplicate:
      return "duplicate";
    case DropReason::kHandlerError:
      return "handler_error";
    case DropReason::kWrongPublisher:
      return "wrong_publisher";
    case DropReason::kForeignMission:
      return "foreign_mission";
  }
  return "unknown";
}

DropCounters::DropCounters(const DropCounters& other) {
  const std::lock_guard lock(other.mutex_);
  counts_ = other.counts_;
}

DropCounters& DropCounters::operator=(const DropCounters& other) {
  if (&other == this) return *this;
  decltype(counts_) copy;
  {
    const std::lock_guard lock(other.mutex_);
    copy = other.counts_;
  }
  const std::lock_guard lock(mutex_);
  counts_ = copy;
  return *this;
}

void DropCounters::record(Topic topic, DropReason reason) {
  const std::lock_guard lock(mutex_);
  ++counts_[static_cast<int>(topic)][static_cast<int>(reason)];
}

std::int64_t DropCounters::count(Topic topic, DropReason reason) const {
  const std::lock_guard lock(mutex_);
  return counts_[static_cast<int>(topic)][static_cast<int>(reason)];
}

std::int64_t DropCounters::total(DropReason reason) const {
  const std::lock_guard lock(mutex_);
  std::int64_t sum = 0;
  for (const auto& topic : counts_) sum += topic[static_cast<int>(reason)];
  return sum;
}

std::int64_t DropCounters::totalInvalid() const {
  std::int64_t sum = 0;
  for (int reason = 0; reason < kDropReasonCount; ++reason) {
    if (static_cast<DropReason>(reason) != DropReason::kDuplicate &&
        static_cast<DropReason>(reason) != DropReason::kForeignMission) {
      sum += total(static_cast<DropReason>(reason));
    }
  }
  return sum;
}

void DropCounters::add(const DropCounters& other) {
  if (&other == this) return;
  decltype(counts_) copy;
  {
    const std::lock_guard lock(other.mutex_);
    copy = other.counts_;
  }
  const std::lock_guard lock(mutex_);
  for (int topic = 0; topic < kTopicCount; ++topic) {
    for (int reason = 0; reason < kDropReasonCount; ++reason) {
      counts_[topic][reason] += copy[topic][reason];
    }
  }
}

bool DropCounters::operator==(const DropCounters& other) const {
  if (&other == this) return true;
  decltype(counts_) theirs;
  {
    const std::lock_guard lock(other.mutex_);
    theirs = other.counts_;
  }
  const std::lock_guard lock(mutex_);
  return counts_ == theirs;
}

}  // namespace igmpc::runtime
