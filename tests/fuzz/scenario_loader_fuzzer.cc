// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: arbitrary bytes as a scenario text file, through what `igmpc run` does with
// one before its mission starts: parseScenario (loadScenario after the file is read), then
// applyOverrides without flags and the accessors the run reads.
//
// A refusal must be a ScenarioError whose message is one line that starts with the source name
// (scenario.h). Findings (each aborts): any other exception, a message breaking that contract, a
// sanitizer report, a crash or a hang.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "igmpc/scenario/scenario.h"
#include "igmpc/scenario/scenario_overrides.h"

namespace {

constexpr const char* kSource = "fuzz.textproto";

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "scenario_loader_fuzzer: %s\n", what.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace igmpc;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Scenario scenario = applyOverrides(parseScenario(text, kSource), ScenarioOverrides{});
    (void)scenarioName(scenario);
    (void)missionKind(scenario);
    (void)plannerSettings(scenario);
  } catch (const ScenarioError& error) {
    const std::string message = error.what();
    if (message.rfind(std::string(kSource) + ":", 0) != 0) {
      finding("the error does not start with the source name: " + message);
    }
    if (message.find_first_of("\r\n") != std::string::npos) {
      finding("the error is not one line: " + message);
    }
  }
  return 0;
}
