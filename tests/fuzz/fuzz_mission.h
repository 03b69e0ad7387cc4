// SPDX-License-Identifier: Apache-2.0
#pragma once

// The mission the DDS sample fuzzer's receiver belongs to, and one valid sample of it per topic
// (the fuzzer's seeds). Small ids and steps, so random bytes can hit a known id or an open step.

#include <vector>

#include "igmpc/runtime/sample_validator.h"
#include "igmpc/runtime/samples.h"

namespace igmpc::fuzz {

/// Robots 0..2, targets (features) 0..5, T = 40 steps.
runtime::MissionIds fuzzMissionIds();

/// The receiver's validator: fuzzMissionIds(), and every topic's steps before kFuzzOldestStep are
/// stale, as for a receiver in the middle of the mission.
inline constexpr int kFuzzOldestStep = 3;
runtime::SampleValidator fuzzValidator();

/// One sample per topic, in Topic order, each accepted by fuzzValidator().
std::vector<runtime::Sample> exampleSamples();

}  // namespace igmpc::fuzz
