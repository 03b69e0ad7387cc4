// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "igmpc/mission/mission_record.h"
#include "igmpc/mission/splam_mission.h"

namespace igmpc {

/// Trc of the covariance a consistent filter would hold along the mission's true path: the same
/// EKF-SLAM equations (11)-(14) with every Jacobian evaluated at the true state (true poses, true
/// displacements, true feature positions) and the features the robot really observed at each
/// step. The EKF's own P is linearised at its estimates and becomes optimistic over long missions
/// (it gains heading information the measurements do not hold; Julier and Uhlmann 2001, Huang and
/// Dissanayake 2007), so its Trc can fall below the floor P(0) allows; this reference cannot
/// (docs/results.md, Table 1). Needs the record's true poses
/// and its observations; trace(P) / rows of the reference at the end.
double truthLinearisedTrc(const SplamMissionConfig& config, const MissionRecord& record);

}  // namespace igmpc
