#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "igmpc/dds/step_journal.h"
#include "igmpc/mission/geolocation_recorder.h"
#include "igmpc/models/uav_model.h"
#include "igmpc/simulation/geolocation_simulator.h"

namespace igmpc::runtime {

/// What the coordinator recorded of one step k -> k + 1, apart from the fused belief (which a
/// restarted coordinator rebuilds from the agents' durable contributions).
struct JournalStep {
  int step = 0;
  std::vector<UavPose> poses;       ///< Step k, in scenario order.
  std::vector<UavPose> next_poses;  ///< Step k + 1 (their rolls are the controls applied).
  std::vector<CameraObservation> observations;  ///< Of step k + 1.
  PlanningSummary planning;
  double budget_seconds = 0.0;  ///< The planning budget (1e9 or more: none).
};

/// The coordinator's record of the mission, persisted step by step (dds::StepJournal, one JSON
/// line a step), so that a coordinator restarted with the same output folder records every step
/// its first life recorded (docs/run-record.md, "Gaps").
class CoordinatorJournal {
 public:
  /// `resume`: read back what a coordinator of mission `mission_tag` wrote to `path` before.
  CoordinatorJournal(std::string path, std::uint64_t mission_tag, bool resume);

  /// The steps read back on resuming, by step.
  const std::map<int, JournalStep>& steps() const { return steps_; }
  /// Appends `step` and flushes it (a failed write is logged and counted).
  void append(const JournalStep& step);

 private:
  dds::StepJournal journal_;
  std::map<int, JournalStep> steps_;
};

}  // namespace igmpc::runtime
