// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <cstdint>
#include <mutex>
#include <string>
#include <string_view>

#include "igmpc/runtime/samples.h"

namespace igmpc::runtime {

/// Why an incoming sample was not used.
enum class DropReason {
  kWrongSize,     ///< A sequence has the wrong length (for example 8 information numbers).
  kNonFinite,     ///< A NaN or infinite number.
  kUnknownId,     ///< A robot or target id the scenario does not have.
  kStaleStep,     ///< A step older than the receiver expects (a replay), or beyond the mission.
  kInconsistent,  ///< Fields that contradict each other (an observation of another robot).
  kDuplicate,     ///< A sequence number already fused: ignored, exactly-once delivery.
  kHandlerError,  ///< The receiving handler threw; the exception was caught and logged.
  /// Secured missions: the sample came from a partition whose publisher may not send it (agent 1
  /// writing robot 0's contribution; publisher_partition.h).
  kWrongPublisher,
  /// The sample belongs to another mission on the same DDS domain (its mission tag differs:
  /// mission_identity.h). Not counted as invalid: it is someone else's, not a bad one.
  kForeignMission,
};
inline constexpr int kDropReasonCount = 9;
std::string_view dropReasonName(DropReason reason);

/// Thread-safe counts of dropped samples per topic and reason.
class DropCounters {
 public:
  DropCounters() = default;
  DropCounters(const DropCounters& other);
  DropCounters& operator=(const DropCounters& other);

  /// Counts one dropped sample.
  void record(Topic topic, DropReason reason);
  std::int64_t count(Topic topic, DropReason reason) const;
  std::int64_t total(DropReason reason) const;
  /// Every drop except duplicates and other missions' samples: the samples that were bad.
  std::int64_t totalInvalid() const;
  /// Adds another set of counts (for the report of a process with several sources).
  void add(const DropCounters& other);
  /// Every count equal.
  bool operator==(const DropCounters& other) const;

 private:
  mutable std::mutex mutex_;
  std::array<std::array<std::int64_t, kDropReasonCount>, kTopicCount> counts_{};
};

}  // namespace igmpc::runtime
