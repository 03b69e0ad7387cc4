// SPDX-License-Identifier: Apache-2.0
#include "igmpc/viewer/foxglove_scene.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "igmpc/viewer/confidence_ellipse.h"

namespace igmpc::viewer {
namespace {

using nlohmann::json;

// ---- The schema: foxglove.SceneUpdate's fields, as github.com/foxglove/schemas defines them.

json typeSchema(const char* type) { return {{"type", type}}; }

json objectSchema(const std::string& title, const json& properties) {
  json schema = {{"type", "object"}, {"properties", properties}};
  if (!title.empty()) schema["title"] = title;
  return schema;
}

json arraySchema(const json& items) { return {{"type", "array"}, {"items", items}}; }

// {sec, nsec}: a time (sec >= 0) or a duration (sec of any sign).
json timeSchema(const char* title, bool non_negative) {
  json sec = typeSchema("integer");
  if (non_negative) sec["minimum"] = 0;
  return objectSchema(
      title,
      {{"sec", sec}, {"nsec", {{"type", "integer"}, {"minimum", 0}, {"maximum", 999999999}}}});
}

json xyzSchema(const char* title) {
  return objectSchema(
      title,
      {{"x", typeSchema("number")}, {"y", typeSchema("number")}, {"z", typeSchema("number")}});
}

json poseSchema() {
  return objectSchema(
      "foxglove.Pose",
      {{"position", xyzSchema("foxglove.Vector3")},
       {"orientation", objectSchema("foxglove.Quaternion", {{"x", typeSchema("number")},
                                                            {"y", typeSchema("number")},
                                                            {"z", typeSchema("number")},
                                                            {"w", typeSchema("number")}})}});
}

json colorSchema() {
  return objectSchema("foxglove.Color", {{"r", typeSchema("number")},
                                         {"g", typeSchema("number")},
                                         {"b", typeSchema("number")},
                                         {"a", typeSchema("number")}});
}

// An enumeration as Foxglove's schemas write one: oneOf {title, const}.
json enumSchema(const char* title, const std::vector<std::pair<const char*, int>>& values) {
  json options = json::array();
  for (const auto& [name, value] : values) options.push_back({{"title", name}, {"const", value}});
  return {{"title", title}, {"oneOf", options}};
}

json indicesSchema() { return arraySchema({{"type", "integer"}, {"minimum", 0}}); }

json arrowSchema() {
  return objectSchema("foxglove.ArrowPrimitive", {{"pose", poseSchema()},
                                                  {"shaft_length", typeSchema("number")},
                                                  {"shaft_diameter", typeSchema("number")},
                                                  {"head_length", typeSchema("number")},
                                                  {"head_diameter", typeSchema("number")},
                                                  {"color", colorSchema()}});
}

json sizedSchema(const char* title) {
  return objectSchema(
      title,
      {{"pose", poseSchema()}, {"size", xyzSchema("foxglove.Vector3")}, {"color", colorSchema()}});
}

json cylinderSchema() {
  return objectSchema("foxglove.CylinderPrimitive", {{"pose", poseSchema()},
                                                     {"size", xyzSchema("foxglove.Vector3")},
                                                     {"bottom_scale", typeSchema("number")},
                                                     {"top_scale", typeSchema("number")},
                                                     {"color", colorSchema()}});
}

json lineSchema() {
  return objectSchema(
      "foxglove.LinePrimitive",
      {{"type",
        enumSchema("foxglove.LineType", {{"LINE_STRIP", 0}, {"LINE_LOOP", 1}, {"LINE_LIST", 2}})},
       {"pose", poseSchema()},
       {"thickness", typeSchema("number")},
       {"scale_invariant", typeSchema("boolean")},
       {"points", arraySchema(xyzSchema("foxglove.Point3"))},
       {"color", colorSchema()},
       {"colors", arraySchema(colorSchema())},
       {"indices", indicesSchema()}});
}

json triangleListSchema() {
  return objectSchema("foxglove.TriangleListPrimitive",
                      {{"pose", poseSchema()},
                       {"points", arraySchema(xyzSchema("foxglove.Point3"))},
                       {"color", colorSchema()},
                       {"colors", arraySchema(colorSchema())},
                       {"indices", indicesSchema()}});
}

json textSchema() {
  return objectSchema("foxglove.TextPrimitive", {{"pose", poseSchema()},
                                                 {"billboard", typeSchema("boolean")},
                                                 {"font_size", typeSchema("number")},
                                                 {"scale_invariant", typeSchema("boolean")},
                                                 {"color", colorSchema()},
                                                 {"text", typeSchema("string")}});
}

json modelSchema() {
  return objectSchema("foxglove.ModelPrimitive",
                      {{"pose", poseSchema()},
                       {"scale", xyzSchema("foxglove.Vector3")},
                       {"color", colorSchema()},
                       {"override_color", typeSchema("boolean")},
                       {"url", typeSchema("string")},
                       {"media_type", typeSchema("string")},
                       {"data", {{"type", "string"}, {"contentEncoding", "base64"}}}});
}

// The fields of SceneEntity, each of which sceneUpdateJson sends (arrays may be empty).
json entitySchema() {
  json entity = objectSchema(
      "foxglove.SceneEntity",
      {{"timestamp", timeSchema("time", true)},
       {"frame_id", typeSchema("string")},
       {"id", typeSchema("string")},
       {"lifetime", timeSchema("duration", false)},
       {"frame_locked", typeSchema("boolean")},
       {"metadata",
        arraySchema(objectSchema("foxglove.KeyValuePair", {{"key", typeSchema("string")},
                                                           {"value", typeSchema("string")}}))},
       {"arrows", arraySchema(arrowSchema())},
       {"cubes", arraySchema(sizedSchema("foxglove.CubePrimitive"))},
       {"spheres", arraySchema(sizedSchema("foxglove.SpherePrimitive"))},
       {"cylinders", arraySchema(cylinderSchema())},
       {"lines", arraySchema(lineSchema())},
       {"triangles", arraySchema(triangleListSchema())},
       {"texts", arraySchema(textSchema())},
       {"models", arraySchema(modelSchema())}});
  json required = json::array();
  for (const auto& [name, field] : entity["properties"].items()) required.push_back(name);
  entity["required"] = required;
  return entity;
}

json deletionSchema() {
  return objectSchema(
      "foxglove.SceneEntityDeletion",
      {{"timestamp", timeSchema("time", true)},
       {"type", enumSchema("foxglove.SceneEntityDeletionType", {{"MATCHING_ID", 0}, {"ALL", 1}})},
       {"id", typeSchema("string")}});
}

// ---- The messages.

constexpr int kLineStrip = 0;
constexpr int kLineLoop = 1;
constexpr double kLineThicknessPixels = 2.0;

struct Rgba {
  double r, g, b, a;
};

// The web page's colours (services/viewer/web/viewer.js), by UAV index.
constexpr std::array<Rgba, 6> kUavColours = {{{0.122, 0.467, 0.706, 1.0},
                                              {0.839, 0.153, 0.157, 1.0},
                                              {0.173, 0.627, 0.173, 1.0},
                                              {0.580, 0.404, 0.741, 1.0},
                                              {1.000, 0.498, 0.055, 1.0},
                                              {0.549, 0.337, 0.294, 1.0}}};
constexpr Rgba kTargetColour{0.0, 0.0, 0.0, 1.0};
constexpr Rgba kZoneColour{0.839, 0.153, 0.157, 0.8};

// UAV sizes [m]: the arrow is drawn to be seen over a working area of a kilometre or two.
constexpr double kArrowShaftLength = 40.0;
constexpr double kArrowShaftDiameter = 6.0;
constexpr double kArrowHeadLength = 20.0;
constexpr double kArrowHeadDiameter = 16.0;
constexpr double kTargetDiameter = 10.0;
constexpr double kLabelHeight = 30.0;  // above the UAV or target [m]
constexpr double kLabelFontSizePixels = 14.0;

json colourJson(const Rgba& c) { return {{"r", c.r}, {"g", c.g}, {"b", c.b}, {"a", c.a}}; }

json scenePoint(double x, double y, double z) { return {{"x", x}, {"y", y}, {"z", z}}; }

// A pose at (x, y, z) turned by `yaw` about z (counter-clockwise from +x, seen from above).
json scenePose(double x, double y, double z, double yaw) {
  return {{"position", scenePoint(x, y, z)},
          {"orientation",
           {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(yaw / 2.0)}, {"w", std::cos(yaw / 2.0)}}}};
}

json identityPose() { return scenePose(0.0, 0.0, 0.0, 0.0); }

json lineJson(int type, const json& points, const Rgba& c) {
  return {{"type", type},
          {"pose", identityPose()},
          {"thickness", kLineThicknessPixels},
          {"scale_invariant", true},
          {"points", points},
          {"color", colourJson(c)},
          {"colors", json::array()},
          {"indices", json::array()}};
}

// A closed curve through `points` (x, y) at height `z`.
json loopJson(const std::vector<Eigen::Vector2d>& points, double z, const Rgba& c) {
  json out = json::array();
  for (const Eigen::Vector2d& p : points) out.push_back(scenePoint(p.x(), p.y(), z));
  return lineJson(kLineLoop, out, c);
}

json labelJson(const std::string& text, double x, double y, double z) {
  return {{"pose", scenePose(x, y, z + kLabelHeight, 0.0)},
          {"billboard", true},
          {"font_size", kLabelFontSizePixels},
          {"scale_invariant", true},
          {"color", colourJson(kTargetColour)},
          {"text", text}};
}

json metadataJson(const std::vector<std::pair<std::string, std::string>>& pairs) {
  json metadata = json::array();
  for (const auto& [key, value] : pairs) metadata.push_back({{"key", key}, {"value", value}});
  return metadata;
}

std::string decimal(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

// An entity with every field of SceneEntity and no primitive yet.
json emptyEntity(const std::string& id, std::uint64_t timestamp_ns) {
  json entity = {
      {"timestamp", {{"sec", timestamp_ns / 1000000000u}, {"nsec", timestamp_ns % 1000000000u}}},
      {"frame_id", std::string(kSceneFrameId)},
      {"id", id},
      {"lifetime", {{"sec", 0}, {"nsec", 0}}},  // until replaced
      {"frame_locked", false},
      {"metadata", json::array()}};
  for (const char* primitives :
       {"arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"}) {
    entity[primitives] = json::array();
  }
  return entity;
}

json uavEntity(const MissionView& view, std::size_t index, int step, const UavPose& now,
               std::uint64_t timestamp_ns) {
  const RobotId robot = view.layout().uavs[index];
  const Rgba colour = kUavColours[index % kUavColours.size()];
  json entity = emptyEntity("uav/" + std::to_string(robot.value), timestamp_ns);
  entity["arrows"].push_back({{"pose", scenePose(now.x, now.y, now.altitude, now.heading)},
                              {"shaft_length", kArrowShaftLength},
                              {"shaft_diameter", kArrowShaftDiameter},
                              {"head_length", kArrowHeadLength},
                              {"head_diameter", kArrowHeadDiameter},
                              {"color", colourJson(colour)}});
  json path = json::array();
  const std::map<int, UavPose>& poses = view.poses(robot);
  for (auto at = poses.begin(); at != poses.end() && at->first <= step; ++at) {
    path.push_back(scenePoint(at->second.x, at->second.y, at->second.altitude));
  }
  entity["lines"].push_back(lineJson(kLineStrip, path, colour));
  std::string plan_step = "none";
  if (const PlanView* plan = view.planInForce(robot, step); plan && plan->path.size() > 1) {
    // The plan is flown at the altitude of the pose it starts from (the model keeps altitude).
    const double altitude = view.pose(robot, plan->step).value_or(now).altitude;
    json points = json::array();
    for (const Eigen::Vector2d& p : plan->path)
      points.push_back(scenePoint(p.x(), p.y(), altitude));
    Rgba faded = colour;
    faded.a = 0.5;
    entity["lines"].push_back(lineJson(kLineStrip, points, faded));
    plan_step = std::to_string(plan->step);
  }
  entity["texts"].push_back(
      labelJson("UAV " + std::to_string(robot.value), now.x, now.y, now.altitude));
  entity["metadata"] = metadataJson({{"step", std::to_string(step)},
                                     {"heading_rad", decimal(now.heading)},
                                     {"roll_rad", decimal(now.roll)},
                                     {"plan_step", plan_step}});
  return entity;
}

json targetEntity(const TargetView& target, const EstimateAtStep& estimate,
                  std::uint64_t timestamp_ns) {
  const Eigen::Vector3d& at = target.estimate;
  json entity = emptyEntity("target/" + std::to_string(target.id.value), timestamp_ns);
  entity["spheres"].push_back(
      {{"pose", scenePose(at.x(), at.y(), at.z(), 0.0)},
       {"size", scenePoint(kTargetDiameter, kTargetDiameter, kTargetDiameter)},
       {"color", colourJson(kTargetColour)}});
  std::vector<std::pair<std::string, std::string>> metadata{
      {"step", std::to_string(estimate.step)}};
  if (target.covariance) {
    const ConfidenceEllipse ellipse = confidenceEllipse95(target.covariance->topLeftCorner<2, 2>());
    entity["lines"].push_back(
        loopJson(ellipsePoints(ellipse, at.head<2>(), kSceneLoopPoints), at.z(), kTargetColour));
    metadata.emplace_back("semi_major_m", decimal(ellipse.semi_major));
    metadata.emplace_back("semi_minor_m", decimal(ellipse.semi_minor));
  }
  for (const NoGoZone& zone : estimate.zones) {
    if (zone.feature != target.id) continue;
    const ConfidenceEllipse circle{zone.radius, zone.radius, 0.0};
    entity["lines"].push_back(
        loopJson(ellipsePoints(circle, zone.centre, kSceneLoopPoints), at.z(), kZoneColour));
    metadata.emplace_back("zone_radius_m", decimal(zone.radius));
  }
  // As the page names it. (Appended: GCC 12 warns of a bogus overlap in "T" + std::string.)
  std::string name = "T";
  name.append(std::to_string(target.id.value));
  entity["texts"].push_back(labelJson(name, at.x(), at.y(), at.z()));
  entity["metadata"] = metadataJson(metadata);
  return entity;
}

}  // namespace

json sceneUpdateSchema() {
  json schema = objectSchema(
      std::string(kSceneUpdateSchemaName),
      {{"deletions", arraySchema(deletionSchema())}, {"entities", arraySchema(entitySchema())}});
  schema["description"] = "An update to the entities displayed in a 3D scene";
  schema["required"] = {"deletions", "entities"};
  return schema;
}

json sceneUpdateJson(const MissionView& view, int step, std::uint64_t timestamp_ns) {
  json entities = json::array();
  const std::vector<RobotId>& uavs = view.layout().uavs;
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    if (const std::optional<UavPose> now = view.pose(uavs[i], step)) {
      entities.push_back(uavEntity(view, i, step, *now, timestamp_ns));
    }
  }
  if (const EstimateAtStep* estimate = view.estimate(step)) {
    for (const TargetView& target : estimate->targets) {
      entities.push_back(targetEntity(target, *estimate, timestamp_ns));
    }
  }
  return {{"deletions", json::array()}, {"entities", entities}};
}

}  // namespace igmpc::viewer
