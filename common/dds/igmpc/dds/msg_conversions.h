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
#include "igmpc/runtime/samples.h"

namespace igmpc::dds {

msg::StepClock toMsg(const runtime::StepClockSample& sample);
runtime::StepClockSample fromMsg(const msg::StepClock& message);

msg::UavPose toMsg(const runtime::UavPoseSample& sample);
runtime::UavPoseSample fromMsg(const msg::UavPose& message);

msg::CameraObservations toMsg(const runtime::CameraObservationsSample& sample);
runtime::CameraObservationsSample fromMsg(const msg::CameraObservations& message);

msg::InformationContribution toMsg(const runtime::ContributionSample& sample);
runtime::ContributionSample fromMsg(const msg::InformationContribution& message);

msg::Detection toMsg(const runtime::DetectionSample& sample);
runtime::DetectionSample fromMsg(const msg::Detection& message);

msg::StepReport toMsg(const runtime::StepReportSample& sample);
runtime::StepReportSample fromMsg(const msg::StepReport& message);

msg::FusedEstimate toMsg(const runtime::FusedEstimateSample& sample);
runtime::FusedEstimateSample fromMsg(const msg::FusedEstimate& message);

msg::Plan toMsg(const runtime::PlanSample& sample);
runtime::PlanSample fromMsg(const msg::Plan& message);

msg::Command toMsg(const runtime::CommandSample& sample);
runtime::CommandSample fromMsg(const msg::Command& message);

msg::Heartbeat toMsg(const runtime::HeartbeatSample& sample);
runtime::HeartbeatSample fromMsg(const msg::Heartbeat& message);

msg::PlanarPoseTruth toMsg(const runtime::PlanarPoseTruthSample& sample);
runtime::PlanarPoseTruthSample fromMsg(const msg::PlanarPoseTruth& message);

msg::RangeBearingObservations toMsg(const runtime::RangeBearingObservationsSample& sample);
runtime::RangeBearingObservationsSample fromMsg(const msg::RangeBearingObservations& message);

msg::UnicycleCommand toMsg(const runtime::UnicycleCommandSample& sample);
runtime::UnicycleCommandSample fromMsg(const msg::UnicycleCommand& message);

}  // namespace igmpc::dds
