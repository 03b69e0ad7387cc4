// SPDX-License-Identifier: Apache-2.0
#pragma once

// Core samples to and from the bytes a Fast DDS writer puts on the wire, through the generated
// PubSubTypes and the adapter's toMsg/fromMsg (common/dds/igmpc/dds/msg_conversions.h): the path
// FastDdsTransport's readers and writers take, without a participant.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "igmpc/runtime/samples.h"

namespace igmpc::fuzz {

/// The serialized payload of `sample`: encapsulation header and CDR body, as the generated
/// PubSubType::serialize makes it. Throws what toMsg throws (InvalidArgument beyond a wire bound)
/// and std::runtime_error if the PubSubType refuses the message.
std::vector<std::uint8_t> serializeSample(const runtime::Sample& sample);

/// The largest payload the topic's writer accepts (the PubSubType's type size) [bytes].
std::size_t maxPayloadSize(runtime::Topic topic);

/// What a FastDdsTransport reader of `topic` makes of a payload of `size` bytes: nothing when the
/// generated PubSubType::deserialize returns false (Fast DDS 2.9.1 then drops the sample before
/// the listener, uncounted), otherwise fromMsg of the message, which throws runtime::InvalidSample
/// exactly when the transport would count a drop. An exception that escapes deserialize itself
/// is not caught here: Fast DDS does not catch it either (it leaves take_next_sample).
std::optional<runtime::Sample> receiveSample(runtime::Topic topic, const std::uint8_t* data,
                                             std::size_t size);

}  // namespace igmpc::fuzz
