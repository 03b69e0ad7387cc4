// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string_view>

#include "igmpc/viewer/mission_view.h"

namespace igmpc::viewer {

/// The frame of every entity of the scene: the mission's world frame (x east, y north, z up:
/// altitude above the ground plane), in metres, as every other channel gives positions.
inline constexpr std::string_view kSceneFrameId = "world";
/// Points of each closed curve of the scene (a 95% ellipse, a no-go zone's circle).
inline constexpr int kSceneLoopPoints = 64;

/// The schema name Foxglove's and Lichtblick's 3D panel draws.
inline constexpr std::string_view kSceneUpdateSchemaName = "foxglove.SceneUpdate";

/// The JSON Schema of foxglove.SceneUpdate (github.com/foxglove/schemas,
/// schemas/jsonschema/SceneUpdate.json): deletions and entities, each entity with every field
/// and primitive of foxglove.SceneEntity, so that every message sceneUpdateJson makes is
/// described by it. Unlike Foxglove's own, it lists the fields it always sends as required.
nlohmann::json sceneUpdateSchema();

/// The 3D scene of `step` as a foxglove.SceneUpdate, every entity in kSceneFrameId and stamped
/// `timestamp_ns` (nanoseconds since the Unix epoch), each replacing the one of the same id:
/// - "uav/ID" for every UAV with a pose at `step`: an arrow at its pose pointing along its
///   heading, its path over steps 0..step and the plan it flies at `step` (planInForce) as line
///   strips at its altitude, and its name;
/// - "target/ID" for every target of the estimate of `step`: a sphere at the estimate, the
///   horizontal 95% ellipse (confidenceEllipse95, if the covariance is known) and its no-go zone
///   (a circle, if the step has one) as line loops at the estimate's height, and its name.
/// No deletions: the team and the targets only grow.
nlohmann::json sceneUpdateJson(const MissionView& view, int step, std::uint64_t timestamp_ns);

}  // namespace igmpc::viewer
