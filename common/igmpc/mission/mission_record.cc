#include "igmpc/mission/mission_record.h"

#include <algorithm>
#include <limits>

namespace igmpc {

void markInterrupted(int steps_done, MissionRecord* record) {
  record->planned_steps = record->steps;
  record->steps = steps_done;
  record->interrupted = true;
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
