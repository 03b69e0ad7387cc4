// SPDX-License-Identifier: Apache-2.0
#pragma once

// Conversions between the generated wire types (idl/igmpc.idl) and the core's types, in one place
// (as OCS2's RosMsgConversions.h). Private to the igmpc_dds target: nothing outside the adapter
// can include the generated header.
//
// toMsg throws igmpc::InvalidArgument when a sample exceeds a wire bound (it could not be
// written). fromMsg throws InvalidSample(kWrongSize) when a sequence has the wrong length; every
// other check (finite numbers, known ids, steps) is SampleValidator's.

#include "igmpc.h"
#include "igmpc/dds/samples.h"

namespace igmpc::dds {

msg::StepClock toMsg(const StepClockSample& sample);
StepClockSample fromMsg(const msg::StepClock& message);

msg::UavPose toMsg(const UavPoseSample& sample);
UavPoseSample fromMsg(const msg::UavPose& message);

msg::CameraObservations toMsg(const CameraObservationsSample& sample);
CameraObservationsSample fromMsg(const msg::CameraObservations& message);

msg::InformationContribution toMsg(const ContributionSample& sample);
ContributionSample fromMsg(const msg::InformationContribution& message);

msg::Detection toMsg(const DetectionSample& sample);
DetectionSample fromMsg(const msg::Detection& message);

msg::StepReport toMsg(const StepReportSample& sample);
StepReportSample fromMsg(const msg::StepReport& message);

msg::FusedEstimate toMsg(const FusedEstimateSample& sample);
FusedEstimateSample fromMsg(const msg::FusedEstimate& message);

msg::Plan toMsg(const PlanSample& sample);
PlanSample fromMsg(const msg::Plan& message);

msg::Command toMsg(const CommandSample& sample);
CommandSample fromMsg(const msg::Command& message);

msg::Heartbeat toMsg(const HeartbeatSample& sample);
HeartbeatSample fromMsg(const msg::Heartbeat& message);

msg::PlanarPoseTruth toMsg(const PlanarPoseTruthSample& sample);
PlanarPoseTruthSample fromMsg(const msg::PlanarPoseTruth& message);

msg::RangeBearingObservations toMsg(const RangeBearingObservationsSample& sample);
RangeBearingObservationsSample fromMsg(const msg::RangeBearingObservations& message);

msg::UnicycleCommand toMsg(const UnicycleCommandSample& sample);
UnicycleCommandSample fromMsg(const msg::UnicycleCommand& message);

}  // namespace igmpc::dds
