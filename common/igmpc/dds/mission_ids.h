// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "igmpc/dds/sample_validator.h"
#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/mission/splam_mission.h"

namespace igmpc::dds {

/// The robot and target (or feature) ids and the length of a mission, for its SampleValidator.
MissionIds missionIds(const GeolocationMissionConfig& config);
MissionIds missionIds(const SplamMissionConfig& config);

}  // namespace igmpc::dds
