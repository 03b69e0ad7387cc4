// SPDX-License-Identifier: Apache-2.0
#pragma once

// The generated wire type of each core sample type, and a way to run code for the sample type of
// a Topic. Only the adapter's own sources and the fuzz targets (tests/fuzz) include this: they
// alone see the generated headers.

#include <fastcdr/exceptions/Exception.h>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <variant>

#include "igmpc.h"
#include "igmpc/core/wire_limits.h"
#include "igmpc/runtime/samples.h"
#include "igmpcPubSubTypes.h"

namespace igmpc::dds {

/// A generated PubSubType whose deserialize refuses a malformed payload instead of throwing.
/// fastddsgen 2.x's deserialize catches only NotEnoughMemoryException; any other Fast CDR
/// exception (BadParamException for a boolean byte other than 0 or 1) escaped into the reader's
/// thread and terminated the process: one bad datagram took a receiver down (found by
/// tests/fuzz/dds_sample_fuzzer).
template <typename Generated>
class SafePubSubType : public Generated {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return Generated::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
  }
};

// The bounds the scenario loader checks (igmpc/core/wire_limits.h) are those of the IDL.
static_assert(static_cast<std::size_t>(msg::kMaxTargets) == wire::kMaxTargets);
static_assert(static_cast<std::size_t>(msg::kMaxPlanSteps) == wire::kMaxPlanSteps);
static_assert(static_cast<std::size_t>(msg::kMaxNameLength) == wire::kMaxNameLength);

template <typename SampleType>
struct Wire;
#define IGMPC_WIRE(SAMPLE, MESSAGE)                              \
  template <>                                                    \
  struct Wire<SAMPLE> {                                          \
    using Message = msg::MESSAGE;                                \
    using PubSubType = SafePubSubType<msg::MESSAGE##PubSubType>; \
  }
IGMPC_WIRE(runtime::StepClockSample, StepClock);
IGMPC_WIRE(runtime::UavPoseSample, UavPose);
IGMPC_WIRE(runtime::CameraObservationsSample, CameraObservations);
IGMPC_WIRE(runtime::ContributionSample, InformationContribution);
IGMPC_WIRE(runtime::DetectionSample, Detection);
IGMPC_WIRE(runtime::StepReportSample, StepReport);
IGMPC_WIRE(runtime::FusedEstimateSample, FusedEstimate);
IGMPC_WIRE(runtime::PlanSample, Plan);
IGMPC_WIRE(runtime::CommandSample, Command);
IGMPC_WIRE(runtime::HeartbeatSample, Heartbeat);
IGMPC_WIRE(runtime::PlanarPoseTruthSample, PlanarPoseTruth);
IGMPC_WIRE(runtime::RangeBearingObservationsSample, RangeBearingObservations);
IGMPC_WIRE(runtime::UnicycleCommandSample, UnicycleCommand);
#undef IGMPC_WIRE

namespace internal {
template <typename F, std::size_t... I>
void withSampleType(runtime::Topic topic, F&& f, std::index_sequence<I...>) {
  (void)((static_cast<std::size_t>(topic) == I
              ? (f(std::type_identity<std::variant_alternative_t<I, runtime::Sample>>{}), true)
              : false) ||
         ...);
}
}  // namespace internal

/// Calls f(std::type_identity<SampleType>{}) with the sample type of `topic`.
template <typename F>
void withSampleType(runtime::Topic topic, F&& f) {
  internal::withSampleType(topic, std::forward<F>(f),
                           std::make_index_sequence<runtime::kTopicCount>{});
}

}  // namespace igmpc::dds
