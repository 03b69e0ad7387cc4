// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/mission/splam_mission.h"
#include "igmpc/runtime/sample_validator.h"

namespace igmpc::runtime {

/// The robot and target (or feature) ids and the length of a mission, for its SampleValidator.
MissionIds missionIds(const GeolocationMissionConfig& config);
MissionIds missionIds(const SplamMissionConfig& config);

}  // namespace igmpc::runtime
