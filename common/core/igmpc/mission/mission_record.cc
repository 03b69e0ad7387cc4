// SPDX-License-Identifier: Apache-2.0
#include "igmpc/mission/mission_record.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace igmpc {

MissionRecord newMissionRecord(const std::string& scenario, const std::string& mission,
                               const PlannerSettings& planner, int options, std::uint64_t seed,
                               int steps, double step_seconds, const std::string& matrix_kind,
                               const WorkingArea& area) {
  MissionRecord record;
  record.scenario = scenario;
  record.mission = mission;
  record.strategy = strategyName(planner.strategy);
  record.horizon = planner.strategy == Strategy::kGreedy ? 1
                   : planner.strategy == Strategy::kMpc  ? planner.horizon
                                                         : 0;
  record.options = options;
  record.seed = seed;
  record.steps = steps;
  record.step_seconds = step_seconds;
  record.matrix_kind = matrix_kind;
  record.area_min_x = area.min_corner.x();
  record.area_min_y = area.min_corner.y();
  record.area_max_x = area.max_corner.x();
  record.area_max_y = area.max_corner.y();
  return record;
}

void markInterrupted(int steps_done, MissionRecord* record) {
  record->planned_steps = record->steps;
  record->steps = steps_done;
  record->interrupted = true;
}

std::vector<int> intermediateZoneSteps(int steps) {
  std::vector<int> chosen;
  for (int i = 1; i <= kIntermediateZoneSnapshots; ++i) {
    const int step = static_cast<int>(
        std::lround(static_cast<double>(i) * steps / (kIntermediateZoneSnapshots + 1)));
    if (step > 0 && step < steps && (chosen.empty() || step > chosen.back())) {
      chosen.push_back(step);
    }
  }
  return chosen;
}

std::vector<ZoneRecord> zoneRecords(const SafeRegion& region) {
  std::vector<ZoneRecord> zones;
  for (const NoGoZone& zone : region.zones()) {
    zones.push_back({zone.feature, zone.centre.x(), zone.centre.y(), zone.radius});
  }
  return zones;
}

void recordDeadline(double budget_seconds, double planning_seconds, MissionRecord* record) {
  // Deadline::in treats budgets from 1e9 s on as no deadline at all; the record writes 0 for
  // none (a real budget is > 0), since run.json holds finite numbers only.
  const bool bounded = budget_seconds < 1e9;
  const double budget = bounded ? budget_seconds : 0.0;
  const bool met = !bounded || planning_seconds <= budget;
  record->deadline_seconds.push_back(budget);
  record->deadline_met.push_back(met);
  record->deadline_overrun_seconds.push_back(met ? 0.0 : planning_seconds - budget);
  record->deadlines_missed += met ? 0 : 1;
}

}  // namespace igmpc
