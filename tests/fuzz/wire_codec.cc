// SPDX-License-Identifier: Apache-2.0
#include "wire_codec.h"

#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>

#include "igmpc/dds/msg_conversions.h"
#include "wire_types.h"

namespace igmpc::fuzz {

using eprosima::fastrtps::rtps::SerializedPayload_t;

std::vector<std::uint8_t> serializeSample(const runtime::Sample& sample) {
  std::vector<std::uint8_t> bytes;
  std::visit(
      [&](const auto& value) {
        using Wire = WireType<std::decay_t<decltype(value)>>;
        typename Wire::Message message = dds::toMsg(value);
        typename Wire::PubSubType type;
        SerializedPayload_t payload(type.getSerializedSizeProvider(&message)());
        if (!type.serialize(&message, &payload)) {
          throw std::runtime_error("serialize refused a " +
                                   std::string(runtime::topicShortName(runtime::topicOf(sample))) +
                                   " message");
        }
        bytes.assign(payload.data, payload.data + payload.length);
      },
      sample);
  return bytes;
}

std::size_t maxPayloadSize(runtime::Topic topic) {
  std::size_t size = 0;
  withSampleType(topic, [&](auto sample_type) {
    using SampleType = typename decltype(sample_type)::type;
    typename WireType<SampleType>::PubSubType type;
    size = type.m_typeSize;
  });
  return size;
}

std::optional<runtime::Sample> receiveSample(runtime::Topic topic, const std::uint8_t* data,
                                             std::size_t size) {
  std::optional<runtime::Sample> received;
  withSampleType(topic, [&](auto sample_type) {
    using SampleType = typename decltype(sample_type)::type;
    using Wire = WireType<SampleType>;
    // Exactly `size` bytes, so AddressSanitizer sees a read past the received payload.
    SerializedPayload_t payload(static_cast<std::uint32_t>(size));
    if (size > 0) std::memcpy(payload.data, data, size);
    payload.length = static_cast<std::uint32_t>(size);
    typename Wire::PubSubType type;
    typename Wire::Message message;
    if (!type.deserialize(&payload, &message)) return;
    received.emplace(std::in_place_type<SampleType>, dds::fromMsg(message));
  });
  return received;
}

}  // namespace igmpc::fuzz
