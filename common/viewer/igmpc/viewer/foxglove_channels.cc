// SPDX-License-Identifier: Apache-2.0
#include "igmpc/viewer/foxglove_channels.h"

#include "igmpc/viewer/foxglove_scene.h"
#include "igmpc/viewer/view_json.h"

namespace igmpc::viewer {
namespace {

using nlohmann::json;

json number() { return {{"type", "number"}}; }
json integer() { return {{"type", "integer"}}; }

json object(const json& properties) {
  json required = json::array();
  for (const auto& [name, type] : properties.items()) required.push_back(name);
  return {{"type", "object"}, {"properties", properties}, {"required", required}};
}

json arrayOf(const json& items) { return {{"type", "array"}, {"items", items}}; }

json stepped(const std::string& title, const json& properties) {
  json schema = object(properties);
  schema["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  schema["title"] = title;
  return schema;
}

std::vector<FoxgloveChannelInfo> makeChannels() {
  const json ellipse = {
      {"oneOf",
       {object({{"semi_major", number()}, {"semi_minor", number()}, {"orientation", number()}}),
        {{"type", "null"}}}}};
  const json pose = object({{"robot", integer()},
                            {"x", number()},
                            {"y", number()},
                            {"altitude", number()},
                            {"heading", number()},
                            {"roll", number()}});
  const json target = object({{"target", integer()},
                              {"x", number()},
                              {"y", number()},
                              {"z", number()},
                              {"ellipse", ellipse}});
  const json zone =
      object({{"target", integer()}, {"x", number()}, {"y", number()}, {"radius", number()}});
  const json plan = object({{"robot", integer()},
                            {"step", integer()},
                            {"rolls", arrayOf(number())},
                            {"path", arrayOf(arrayOf(number()))}});
  const json process = object({{"role", {{"type", "string"}}},
                               {"robot", {{"type", {"integer", "null"}}}},
                               {"state", {{"type", "string"}}},
                               {"step", integer()},
                               {"connected", {{"type", "boolean"}}},
                               {"age_seconds", number()},
                               {"heartbeats", integer()}});
  const json uav_counts = object({{"robot", integer()},
                                  {"commands", integer()},
                                  {"fallback_steps", integer()},
                                  {"plans", integer()},
                                  {"late_plans", integer()},
                                  {"off_plan_steps", integer()}});
  const json drop_count = object(
      {{"topic", {{"type", "string"}}}, {"reason", {{"type", "string"}}}, {"count", integer()}});
  const json viewer_drops = {{"oneOf",
                              {object({{"total", integer()},
                                       {"invalid", integer()},
                                       {"foreign_mission", integer()},
                                       {"duplicate", integer()},
                                       {"counts", arrayOf(drop_count)}}),
                               {{"type", "null"}}}}};
  return {
      {FoxgloveChannel::kUavPoses, "/igmpc/uav_poses", "igmpc.UavPoses",
       stepped("igmpc.UavPoses", {{"step", integer()}, {"uavs", arrayOf(pose)}}).dump()},
      {FoxgloveChannel::kTargetEstimates, "/igmpc/target_estimates", "igmpc.TargetEstimates",
       stepped("igmpc.TargetEstimates", {{"step", integer()}, {"targets", arrayOf(target)}})
           .dump()},
      {FoxgloveChannel::kNoGoZones, "/igmpc/no_go_zones", "igmpc.NoGoZones",
       stepped("igmpc.NoGoZones", {{"step", integer()}, {"zones", arrayOf(zone)}}).dump()},
      {FoxgloveChannel::kObjective, "/igmpc/objective", "igmpc.Objective",
       stepped("igmpc.Objective", {{"step", integer()},
                                   {"name", {{"type", "string"}}},
                                   {"value", {{"type", {"number", "null"}}}}})
           .dump()},
      {FoxgloveChannel::kPlans, "/igmpc/plans", "igmpc.Plans",
       stepped("igmpc.Plans", {{"step", integer()}, {"plans", arrayOf(plan)}}).dump()},
      {FoxgloveChannel::kHealth, "/igmpc/health", "igmpc.Health",
       stepped("igmpc.Health", {{"processes", arrayOf(process)},
                                {"uavs", arrayOf(uav_counts)},
                                {"viewer_drops", viewer_drops}})
           .dump()},
      {FoxgloveChannel::kScene, "/igmpc/scene", std::string(kSceneUpdateSchemaName),
       sceneUpdateSchema().dump()},
  };
}

}  // namespace

const std::vector<FoxgloveChannelInfo>& foxgloveChannels() {
  static const std::vector<FoxgloveChannelInfo> channels = makeChannels();
  return channels;
}

std::vector<FoxgloveMessage> stepMessages(const MissionView& view, int step,
                                          std::uint64_t timestamp_ns, bool scene) {
  std::vector<FoxgloveMessage> messages{
      {FoxgloveChannel::kUavPoses, uavPosesJson(view, step)},
      {FoxgloveChannel::kTargetEstimates, targetEstimatesJson(view, step)},
      {FoxgloveChannel::kNoGoZones, noGoZonesJson(view, step)},
      {FoxgloveChannel::kObjective, objectiveJson(view, step)}};
  if (scene)
    messages.push_back({FoxgloveChannel::kScene, sceneUpdateJson(view, step, timestamp_ns)});
  return messages;
}

}  // namespace igmpc::viewer
