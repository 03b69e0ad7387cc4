// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>

namespace igmpc::wire {

// Bounds of the fleet's wire types (idl/igmpc.idl): a sample beyond them cannot be written, so a
// mission that needs more cannot run distributed. They live in the core so that the scenario
// loader can refuse such a mission when it is loaded, in every binary alike, without depending
// on the DDS adapter; the adapter static_asserts that the generated constants equal these
// (common/dds/igmpc/dds/wire_types.h).

/// Targets (geolocation) or features (SPLAM) of one mission: a step's observations of one robot
/// and the fused estimate carry at most this many.
inline constexpr std::size_t kMaxTargets = 256;
/// Controls in one robot's plan (horizon times hold steps); the coordinator sends the first ones.
inline constexpr std::size_t kMaxPlanSteps = 512;
/// Characters of the scenario name, which every heartbeat carries.
inline constexpr std::size_t kMaxNameLength = 64;

}  // namespace igmpc::wire
