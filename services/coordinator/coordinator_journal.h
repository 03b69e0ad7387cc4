// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "igmpc/mission/geolocation_fusion_centre.h"
#include "igmpc/runtime/step_journal.h"

namespace igmpc::runtime {

/// The coordinator's record of the mission, persisted step by step (runtime::StepJournal, one JSON
/// line a step), so that a coordinator restarted with the same output folder records every step
/// its first life recorded (docs/run-record.md, "Gaps").
class CoordinatorJournal {
 public:
  /// `resume`: read back what a coordinator of mission `mission_tag` wrote to `path` before.
  CoordinatorJournal(std::string path, std::uint64_t mission_tag, bool resume);

  /// The steps read back on resuming, by step.
  const std::map<int, GeolocationStepRecord>& steps() const { return steps_; }
  /// Appends the planned step `step` and flushes it (a failed write is logged and counted).
  void append(const GeolocationStepRecord& step);

 private:
  runtime::StepJournal journal_;
  std::map<int, GeolocationStepRecord> steps_;
};

}  // namespace igmpc::runtime
