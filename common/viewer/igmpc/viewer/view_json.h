// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <nlohmann/json.hpp>

#include "igmpc/viewer/mission_view.h"

namespace igmpc::viewer {

/// The JSON messages of the viewer (docs/viewer.md lists their fields). Units: metres, radians,
/// seconds. Every message is an object; the web page's carry a "type".

/// {"type": "snapshot", ...}: everything the web page draws: the layout, every UAV's path and
/// newest pose, plan and counts, the newest estimate with 95% ellipses and zones, the objective
/// over steps and each process's health (ages from `now_seconds`).
nlohmann::json snapshotJson(const MissionView& view, double now_seconds);

/// The UAV poses of `step` ({"step", "uavs": [{"robot", "x", "y", "altitude", "heading",
/// "roll"}]}); only the UAVs whose pose of that step is known.
nlohmann::json uavPosesJson(const MissionView& view, int step);
/// The fused estimate of `step` ({"step", "targets": [{"target", "x", "y", "z", "ellipse"}]});
/// "ellipse" ({"semi_major", "semi_minor", "orientation"}, the horizontal 95% ellipse) is null
/// where the covariance is unknown. Empty targets if the step's estimate is unknown.
nlohmann::json targetEstimatesJson(const MissionView& view, int step);
/// The no-go zones of `step` ({"step", "zones": [{"target", "x", "y", "radius"}]}).
nlohmann::json noGoZonesJson(const MissionView& view, int step);
/// The objective of `step` ({"step", "name", "value"}); value null if unknown.
nlohmann::json objectiveJson(const MissionView& view, int step);
/// The plans made at `step` ({"step", "plans": [{"robot", "rolls", "path": [[x, y], ...]}]}).
nlohmann::json plansJson(const MissionView& view, int step);
/// Every process heard ({"processes": [{"role", "robot", "state", "step", "connected",
/// "age_seconds", "heartbeats"}]}), what the viewer knows of each UAV's plans ({"uavs":
/// [{"robot", "commands", "fallback_steps", "plans", "late_plans", "off_plan_steps"}]}:
/// MissionView's counts) and the viewer's own drops ({"viewer_drops": {"total", "invalid",
/// "foreign_mission", "duplicate", "counts": [{"topic", "reason", "count"}]}}, non-zero counts
/// only; null in a replay).
nlohmann::json healthJson(const MissionView& view, double now_seconds);

}  // namespace igmpc::viewer
