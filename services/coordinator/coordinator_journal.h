#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <vector>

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

/// The coordinator's record of the mission, persisted step by step as JSON lines (the first
/// line names the mission), so that a coordinator restarted in the same output folder records
/// every step its first life recorded (docs/reliability.md). Each step is flushed to the file
/// before the next is planned. A journal of another mission, or of a fresh start, is begun anew.
class CoordinatorJournal {
 public:
  /// `resume`: read what a coordinator of mission `mission_tag` wrote to `path` before (a
  /// restart); otherwise, or if the file is another mission's, start it empty.
  CoordinatorJournal(std::string path, std::uint64_t mission_tag, bool resume);

  /// The steps read back on resuming, by step.
  const std::map<int, JournalStep>& steps() const { return steps_; }
  /// Appends `step` and flushes it. A failed write is logged (once) and counted: the record of
  /// that step would not survive a restart.
  void append(const JournalStep& step);
  int failedWrites() const { return failed_writes_; }

 private:
  std::string path_;
  std::ofstream out_;
  std::map<int, JournalStep> steps_;
  int failed_writes_ = 0;
};

}  // namespace igmpc::runtime
