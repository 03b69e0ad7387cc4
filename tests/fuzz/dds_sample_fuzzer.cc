// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: arbitrary bytes as a received DDS sample. The first byte picks the topic (its
// value modulo the topic count), the rest is the serialized payload (encapsulation header and CDR
// body) a Fast DDS reader hands to the generated PubSubType::deserialize. A payload the reader
// would deliver then takes the path of FastDdsTransport's listener and the runtimes' handlers:
// fromMsg, publisherPartition, SampleValidator::check.
//
// Findings (each aborts): a sanitizer report, a crash or hang; an exception other than
// InvalidSample out of fromMsg, or any exception out of deserialize or the checks (the transport
// catches them around take_next_sample, but in Fast DDS 2.9.1 a sample whose deserialize throws
// stays at the head of the reader's history, so every later take throws again and the topic is
// blocked for that reader); and a sample the conversions accepted that cannot be written back
// within the type's size or changes on a second trip over the wire.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "fuzz_mission.h"
#include "igmpc/runtime/invalid_sample.h"
#include "igmpc/runtime/publisher_partition.h"
#include "igmpc/runtime/sample_validator.h"
#include "wire_codec.h"

namespace {

using namespace igmpc;

[[noreturn]] void finding(runtime::Topic topic, const std::string& what) {
  std::fprintf(stderr, "dds_sample_fuzzer: %s sample: %s\n",
               std::string(runtime::topicShortName(topic)).c_str(), what.c_str());
  std::abort();
}

// A sample the receiver accepted the conversions of must go back over the wire unchanged: the
// coordinator republishes what it received (plans, estimates), and a writer refuses what does not
// fit the type size.
void checkRoundTrip(runtime::Topic topic, const runtime::Sample& sample) {
  const std::vector<std::uint8_t> wire = fuzz::serializeSample(sample);
  if (wire.size() > fuzz::maxPayloadSize(topic)) {
    finding(topic, "accepted, but its payload of " + std::to_string(wire.size()) +
                       " bytes exceeds the type size " +
                       std::to_string(fuzz::maxPayloadSize(topic)));
  }
  const std::optional<runtime::Sample> again = fuzz::receiveSample(topic, wire.data(), wire.size());
  if (!again) finding(topic, "its own serialization does not deserialize");
  if (fuzz::serializeSample(*again) != wire) finding(topic, "changes on a second trip");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const runtime::SampleValidator validator = fuzz::fuzzValidator();
  const auto topic = static_cast<runtime::Topic>(data[0] % runtime::kTopicCount);
  std::optional<runtime::Sample> sample;
  try {
    sample = fuzz::receiveSample(topic, data + 1, size - 1);
  } catch (const runtime::InvalidSample&) {
    return 0;  // Counted and dropped by the transport.
  }
  if (!sample) return 0;  // Dropped by Fast DDS itself.
  if (runtime::topicOf(*sample) != topic) finding(topic, "converted to another topic's sample");
  (void)runtime::publisherPartition(*sample);
  (void)validator.check(*sample);
  checkRoundTrip(topic, *sample);
  return 0;
}
