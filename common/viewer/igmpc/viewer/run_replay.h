// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "igmpc/mission/mission_record.h"
#include "igmpc/viewer/mission_view.h"

namespace igmpc::viewer {

/// One step of a finished geolocation run as the view shows it.
struct ReplayStep {
  int step = 0;
  std::vector<std::pair<RobotId, UavPose>> poses;  ///< Every UAV's true pose of the step.
  EstimateAtStep estimate;
};

/// A finished geolocation run (run.json, docs/run-record.md) as a sequence of view updates, to
/// watch it again at any speed. What a record keeps differs from the live samples: the
/// estimates of every step, but the information matrix of the last step only (so ellipses show
/// at the last step only) and the zones at step 0, at the intermediate steps and at the end
/// (each step shows the latest snapshot up to it); plans are not recorded.
class RunReplay {
 public:
  /// Throws InvalidArgument naming `source` (the file) if `record` is not a geolocation record
  /// or its per-step lists do not hold `steps` + 1 entries.
  RunReplay(const MissionRecord& record, const std::string& source);

  const MissionLayout& layout() const { return layout_; }
  /// Steps 0..T.
  const std::vector<ReplayStep>& steps() const { return steps_; }
  /// Applies step `index` of steps() to `view`.
  void apply(std::size_t index, MissionView& view) const;

 private:
  MissionLayout layout_;
  std::vector<ReplayStep> steps_;
};

}  // namespace igmpc::viewer
