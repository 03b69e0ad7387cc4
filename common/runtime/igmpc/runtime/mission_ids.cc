// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/mission_ids.h"

namespace igmpc::runtime {

MissionIds missionIds(const GeolocationMissionConfig& config) {
  MissionIds ids;
  for (const GeolocationUavConfig& uav : config.uavs) ids.robots.push_back(uav.id);
  for (const GeolocationTargetConfig& target : config.targets) ids.targets.push_back(target.id);
  ids.steps = config.steps;
  return ids;
}

MissionIds missionIds(const SplamMissionConfig& config) {
  MissionIds ids;
  ids.robots.push_back(config.robot);
  for (const SimulatedFeature& feature : config.features) ids.targets.push_back(feature.id);
  ids.steps = config.steps;
  return ids;
}

}  // namespace igmpc::runtime
