// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/scenario/scenario.h"

namespace igmpc::viewer::test {

/// The paper's geolocation mission (scenarios/geolocation_paper.textproto) cut to `steps`.
inline GeolocationMissionConfig paperMissionOf(int steps) {
  GeolocationMissionConfig config = std::get<GeolocationMissionConfig>(
      loadScenario(IGMPC_SOURCE_DIR "/scenarios/geolocation_paper.textproto").mission);
  config.steps = steps;
  return config;
}

}  // namespace igmpc::viewer::test
