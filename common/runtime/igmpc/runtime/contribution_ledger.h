// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <vector>

#include "igmpc/core/ids.h"
#include "igmpc/runtime/samples.h"

namespace igmpc::runtime {

/// A robot numbers the contributions and detections of step k from firstSequenceNumber(k) on,
/// without gaps. The numbers depend only on the step and the order within it, so an agent
/// restarted after a crash numbers a step exactly as its previous incarnation did, and whatever
/// both sent is refused the second time.
inline constexpr std::int64_t kSequenceNumbersPerStep = std::int64_t{1} << 12;
constexpr std::int64_t firstSequenceNumber(int step) { return step * kSequenceNumbersPerStep; }
/// The step a sequence number belongs to.
constexpr std::int64_t stepOfSequenceNumber(std::int64_t number) {
  return number / kSequenceNumbersPerStep;
}

/// Exactly-once bookkeeping of the contributions and detections the coordinator fuses. Each
/// carries its robot's sequence number; a step report says which numbers belong to a step. A
/// duplicate (robot, number) is refused; numbers missing when a step is fused are gaps.
class ContributionLedger {
 public:
  /// True the first time (robot, number) is seen; false for a duplicate, which must be ignored.
  bool admit(RobotId robot, std::int64_t sequence_number);

  /// Records a step report; false (and ignored) if (robot, step) was reported before.
  bool report(const StepReportSample& report);

  bool hasReport(RobotId robot, int step) const;
  /// True when the report of (robot, step) arrived and every number it names was admitted.
  bool complete(RobotId robot, int step) const;
  /// True when `robot` reported a step after `step`. Reports of one writer arrive in order, so
  /// without a report of `step` by then, the robot skipped it (it was hung, restarted or cut
  /// off) and will not report it.
  bool reportedAfter(RobotId robot, int step) const;
  /// True when every report of `robot` up to `step` is complete.
  bool completeThrough(RobotId robot, int step) const;
  /// The numbers of (robot, step)'s report not admitted yet (empty without a report).
  std::vector<std::int64_t> missing(RobotId robot, int step) const;

  std::int64_t duplicates() const { return duplicates_; }
  /// Sequence numbers found missing when their step was fused (noteGaps).
  std::int64_t gaps() const { return gaps_; }
  /// Adds `count` numbers found missing when a step had to be fused without them.
  void noteGaps(std::int64_t count) { gaps_ += count; }

 private:
  struct Range {
    std::int64_t first = 0;
    std::int64_t end = 0;
  };
  std::map<RobotId, std::set<std::int64_t>> admitted_;  // robot -> numbers
  std::map<RobotId, std::map<int, Range>> reports_;     // robot -> step -> numbers
  std::int64_t duplicates_ = 0;
  std::int64_t gaps_ = 0;
};

}  // namespace igmpc::runtime
