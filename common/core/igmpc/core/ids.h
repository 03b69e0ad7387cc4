// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <functional>

namespace igmpc {

/// A strongly typed integer id, so a robot id cannot be passed where a target id is expected.
template <typename Tag>
struct Id {
  std::int32_t value = -1;
  constexpr Id() = default;
  constexpr explicit Id(std::int32_t v) : value(v) {}
  friend constexpr bool operator==(Id a, Id b) { return a.value == b.value; }
  friend constexpr bool operator!=(Id a, Id b) { return a.value != b.value; }
  friend constexpr bool operator<(Id a, Id b) { return a.value < b.value; }
};

struct RobotTag {};
struct TargetTag {};
/// Identifies a robot (UAV or unicycle) in a mission.
using RobotId = Id<RobotTag>;
/// Identifies a stationary feature or ground target; data association is known from this id.
using TargetId = Id<TargetTag>;

}  // namespace igmpc

template <typename Tag>
struct std::hash<igmpc::Id<Tag>> {
  std::size_t operator()(igmpc::Id<Tag> id) const noexcept { return std::hash<int>{}(id.value); }
};
