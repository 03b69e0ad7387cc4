// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "igmpc/core/ids.h"
#include "igmpc/runtime/drop_counters.h"
#include "igmpc/runtime/invalid_sample.h"
#include "igmpc/runtime/samples.h"

namespace igmpc::runtime {

/// What a receiver knows about the mission, to judge incoming samples.
struct MissionIds {
  std::vector<RobotId> robots;
  std::vector<TargetId> targets;  ///< Targets (geolocation) or features (SPLAM).
  int steps = 0;                  ///< T: valid steps are 0..T.
};

/// Checks incoming samples before a runtime uses them: every robot and target id known, every
/// number finite, sizes within the mission (no more observations than targets, information
/// matrices symmetric), and last the step: within 0..T and not older than the receiver expects
/// (a replayed sample). The order makes the reason of a drop independent of when the sample
/// arrives: a NaN sample counts as non-finite whether or not its step is still open. Malformed
/// wire sizes are caught earlier, by the conversions. Not thread-safe: use it from the runtime's
/// own thread.
class SampleValidator {
 public:
  explicit SampleValidator(MissionIds ids);

  /// From now on, samples of `topic` with a step below `step` are stale.
  void setOldestStep(Topic topic, int step);
  int oldestStep(Topic topic) const { return oldest_step_[static_cast<int>(topic)]; }

  /// Why `sample` must not be used, or nothing if it may be.
  std::optional<InvalidSample> check(const Sample& sample) const;

  /// check(), and on failure counts the reason in `drops` and logs a warning. True if usable.
  bool accept(const Sample& sample, DropCounters& drops) const;

  bool knownRobot(RobotId robot) const { return robots_.contains(robot); }
  bool knownTarget(TargetId target) const { return targets_.contains(target); }

 private:
  void checkStep(Topic topic, int step, const char* what) const;
  void checkRobot(RobotId robot, const char* what) const;
  void checkTarget(TargetId target, const char* what) const;
  /// A contribution's or detection's number must be one of its step (firstSequenceNumber).
  static void checkSequenceNumber(std::int64_t number, int step, const char* what);

  std::set<RobotId> robots_;
  std::set<TargetId> targets_;
  int steps_;
  std::array<int, kTopicCount> oldest_step_{};
};

}  // namespace igmpc::runtime
