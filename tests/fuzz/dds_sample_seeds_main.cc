// SPDX-License-Identifier: Apache-2.0
// igmpc_dds_sample_seeds DIR: writes the DDS sample fuzzer's seed corpus into DIR, one file per
// topic named after it: the topic's index byte and the serialized payload of a valid sample
// (fuzz_mission.h). Fails if a sample is not accepted by the fuzzer's validator, so every seed
// reaches the end of the receive path.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fuzz_mission.h"
#include "wire_codec.h"

int main(int argc, char** argv) {
  using namespace igmpc;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  const std::filesystem::path dir(argv[1]);
  std::filesystem::create_directories(dir);
  const runtime::SampleValidator validator = fuzz::fuzzValidator();
  for (const runtime::Sample& sample : fuzz::exampleSamples()) {
    const runtime::Topic topic = runtime::topicOf(sample);
    const std::string name(runtime::topicShortName(topic));
    if (const auto invalid = validator.check(sample)) {
      std::fprintf(stderr, "seed %s is not valid: %s\n", name.c_str(), invalid->what());
      return 1;
    }
    std::vector<std::uint8_t> bytes{static_cast<std::uint8_t>(topic)};
    const std::vector<std::uint8_t> payload = fuzz::serializeSample(sample);
    bytes.insert(bytes.end(), payload.begin(), payload.end());
    std::ofstream file(dir / name, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
    if (!file) {
      std::fprintf(stderr, "%s: cannot write\n", (dir / name).c_str());
      return 1;
    }
  }
  return 0;
}
