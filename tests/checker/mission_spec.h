// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "geolocation_run_checker.h"
#include "igmpc/mission/geolocation_mission.h"

namespace igmpc::check {

/// The data the checker needs from a loaded geolocation scenario (only numbers are copied: the
/// checker never calls the library's models).
MissionSpec missionSpecOf(const GeolocationMissionConfig& config);

}  // namespace igmpc::check
