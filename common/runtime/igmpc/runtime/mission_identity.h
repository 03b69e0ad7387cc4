// SPDX-License-Identifier: Apache-2.0
#pragma once

// Who a sample belongs to, so that missions sharing one DDS domain never mix (docs/runtime.md,
// "Missions on one domain"). Every sample carries its mission's tag; a reader drops and counts
// samples with another (DropReason::kForeignMission). A heartbeat also carries its process's
// instance, which tells two processes claiming one role and robot apart.

#include <cstdint>
#include <string_view>

namespace igmpc::runtime {

/// The tag of a mission: a 64-bit FNV-1a digest of the scenario file's text, the overrides given
/// on the command line (which include the seed) and the run id. Every process of one launch
/// computes the same; two launches differ if any of the three does (launch-local.sh gives each
/// launch its own run id).
std::uint64_t missionTag(std::string_view scenario_text, std::string_view overrides,
                         std::string_view run_id);

/// This process's instance: drawn from std::random_device once, the same for every call.
std::uint64_t processInstance();

}  // namespace igmpc::runtime
