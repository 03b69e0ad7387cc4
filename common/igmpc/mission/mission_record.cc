#include "igmpc/mission/mission_record.h"

namespace igmpc {

std::vector<ZoneRecord> zoneRecords(const SafeRegion& region) {
  std::vector<ZoneRecord> zones;
  for (const NoGoZone& zone : region.zones()) {
    zones.push_back({zone.feature, zone.centre.x(), zone.centre.y(), zone.radius});
  }
  return zones;
}

}  // namespace igmpc
