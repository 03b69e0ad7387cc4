// SPDX-License-Identifier: Apache-2.0
#include "igmpc/viewer/foxglove_scene.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <set>
#include <string>

#include "igmpc/constraints/no_go_zone.h"

namespace igmpc::viewer {
namespace {

using nlohmann::json;

MissionLayout twoUavsThreeTargets() {
  MissionLayout layout;
  layout.scenario = "test";
  layout.steps = 5;
  layout.step_seconds = 1.5;
  layout.uavs = {RobotId(0), RobotId(1)};
  layout.targets = {TargetId(0), TargetId(1), TargetId(2)};
  return layout;
}

/// A horizontal covariance with eigenvalues 36 and 4 [m^2], its major axis at 30 degrees.
Eigen::Matrix3d rotatedCovariance() {
  const double angle = std::numbers::pi / 6;
  Eigen::Matrix2d rotation;
  rotation << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  Eigen::Matrix3d covariance = Eigen::Vector3d(1.0, 1.0, 9.0).asDiagonal();
  covariance.topLeftCorner<2, 2>() =
      rotation * Eigen::Vector2d(36.0, 4.0).asDiagonal() * rotation.transpose();
  return covariance;
}

/// Step 1 known for both UAVs (and step 2 for UAV 0), an estimate of step 1 with targets 0 and 2
/// (target 2's covariance unknown), target 0's zone, and a plan of UAV 0 made at step 0.
MissionView missionAtStepOne() {
  MissionView view(twoUavsThreeTargets());
  for (int step = 0; step <= 1; ++step) {
    view.setPose(RobotId(0), step, UavPose{10.0 * step, 0.0, 400.0, 0.5, 0.1});
    view.setPose(RobotId(1), step, UavPose{0.0, 10.0 * step, 450.0, -2.0, 0.0});
  }
  view.setPose(RobotId(0), 2, UavPose{20.0, 0.0, 400.0, 0.5, 0.1});  // beyond the scene's step
  view.setPlan(PlanView{RobotId(0), 0, {0.1, 0.2}, {{0, 0}, {10, 0}, {20, 1}}});
  EstimateAtStep estimate;
  estimate.step = 1;
  estimate.targets.push_back(TargetView{TargetId(0), {100.0, -50.0, 2.0}, rotatedCovariance()});
  estimate.targets.push_back(TargetView{TargetId(2), {-80.0, 40.0, 0.0}, std::nullopt});
  estimate.zones.push_back(NoGoZone{TargetId(0), {100.0, -50.0}, 25.0});
  view.setEstimate(estimate);
  return view;
}

const json& entityOf(const json& scene, const std::string& id) {
  for (const json& entity : scene["entities"]) {
    if (entity["id"] == id) return entity;
  }
  static const json kNone;
  ADD_FAILURE() << "no entity " << id;
  return kNone;
}

Eigen::Vector3d pointOf(const json& point) {
  return {point["x"].get<double>(), point["y"].get<double>(), point["z"].get<double>()};
}

/// Why `value` does not fit `schema`, "" if it does: the parts of JSON Schema that
/// sceneUpdateSchema uses (type, properties, required, items, oneOf, const, minimum, maximum).
/// Every field of an object must be one of its properties.
std::string schemaMismatch(const json& value, const json& schema, const std::string& where) {
  if (schema.contains("oneOf")) {
    for (const json& option : schema["oneOf"]) {
      if (schemaMismatch(value, option, where).empty()) return "";
    }
    return where + ": fits none of its options";
  }
  if (schema.contains("const")) return value == schema["const"] ? "" : where + ": not the const";
  const std::string type = schema.value("type", "");
  if (type == "object") {
    if (!value.is_object()) return where + ": not an object";
    for (const auto& [key, field] : value.items()) {
      if (!schema["properties"].contains(key)) return where + "." + key + ": not in the schema";
      const std::string why = schemaMismatch(field, schema["properties"][key], where + "." + key);
      if (!why.empty()) return why;
    }
    for (const json& name : schema.value("required", json::array())) {
      if (!value.contains(name.get<std::string>())) return where + ": no " + name.dump();
    }
    return "";
  }
  if (type == "array") {
    if (!value.is_array()) return where + ": not an array";
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string why =
          schemaMismatch(value[i], schema["items"], where + "[" + std::to_string(i) + "]");
      if (!why.empty()) return why;
    }
    return "";
  }
  if (type == "number" || type == "integer") {
    if (!value.is_number() || (type == "integer" && !value.is_number_integer())) {
      return where + ": not an " + type;
    }
    if (schema.contains("minimum") && value.get<double>() < schema["minimum"].get<double>()) {
      return where + ": below the minimum";
    }
    if (schema.contains("maximum") && value.get<double>() > schema["maximum"].get<double>()) {
      return where + ": above the maximum";
    }
    return "";
  }
  if (type == "string") return value.is_string() ? "" : where + ": not a string";
  if (type == "boolean") return value.is_boolean() ? "" : where + ": not a boolean";
  return where + ": the schema has no type";
}

TEST(FoxgloveScene, OneEntityPerUavAndPerTargetOfTheStepAllInTheWorldFrame) {
  const MissionView view = missionAtStepOne();
  const std::uint64_t stamp = 1'700'000'000'123'456'789ull;
  const json scene = sceneUpdateJson(view, 1, stamp);
  ASSERT_EQ(scene["entities"].size(), 4u) << "2 UAVs and the estimate's 2 targets";
  std::set<std::string> ids;
  for (const json& entity : scene["entities"]) {
    ids.insert(entity["id"]);
    EXPECT_EQ(entity["frame_id"], kSceneFrameId);
    EXPECT_EQ(entity["timestamp"]["sec"], 1'700'000'000);
    EXPECT_EQ(entity["timestamp"]["nsec"], 123'456'789);
  }
  EXPECT_EQ(ids, (std::set<std::string>{"uav/0", "uav/1", "target/0", "target/2"}));
  EXPECT_TRUE(scene["deletions"].empty());
  // A step without an estimate has the UAVs only; a step without poses nothing of them.
  EXPECT_EQ(sceneUpdateJson(view, 2, stamp)["entities"].size(), 1u);
  EXPECT_TRUE(sceneUpdateJson(view, 4, stamp)["entities"].empty());
}

TEST(FoxgloveScene, AUavIsAnArrowAlongItsHeadingWithItsPathSoFarAndItsPlanAtItsAltitude) {
  const MissionView view = missionAtStepOne();
  const json uav = entityOf(sceneUpdateJson(view, 1, 0), "uav/0");
  ASSERT_EQ(uav["arrows"].size(), 1u);
  const json& arrow_pose = uav["arrows"][0]["pose"];
  EXPECT_EQ(pointOf(arrow_pose["position"]), Eigen::Vector3d(10.0, 0.0, 400.0));
  const json& q = arrow_pose["orientation"];
  // A turn about z only: the arrow (+x at identity) points along the heading.
  EXPECT_DOUBLE_EQ(q["x"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(q["y"].get<double>(), 0.0);
  EXPECT_NEAR(2.0 * std::atan2(q["z"].get<double>(), q["w"].get<double>()), 0.5, 1e-12);
  ASSERT_EQ(uav["lines"].size(), 2u);
  const json& path = uav["lines"][0]["points"];
  ASSERT_EQ(path.size(), 2u) << "steps 0 and 1, not the later step 2";
  EXPECT_EQ(pointOf(path[1]), Eigen::Vector3d(10.0, 0.0, 400.0));
  const json& plan = uav["lines"][1]["points"];
  ASSERT_EQ(plan.size(), 3u);
  EXPECT_EQ(pointOf(plan[2]), Eigen::Vector3d(20.0, 1.0, 400.0));
  // UAV 1 has no plan: its path alone.
  EXPECT_EQ(entityOf(sceneUpdateJson(view, 1, 0), "uav/1")["lines"].size(), 1u);
}

TEST(FoxgloveScene, TheEllipseLiesAt2Point4477SqrtEigenvalueFromTheEstimateAndTheZoneAtItsRadius) {
  EXPECT_NEAR(kConfidence95Scale2d, 2.4477, 1e-4);
  const MissionView view = missionAtStepOne();
  const json target = entityOf(sceneUpdateJson(view, 1, 0), "target/0");
  const Eigen::Vector3d centre(100.0, -50.0, 2.0);
  ASSERT_EQ(target["spheres"].size(), 1u);
  EXPECT_EQ(pointOf(target["spheres"][0]["pose"]["position"]), centre);
  ASSERT_EQ(target["lines"].size(), 2u) << "the ellipse and the zone";

  const Eigen::Matrix2d covariance = rotatedCovariance().topLeftCorner<2, 2>();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
  const double semi_major = kConfidence95Scale2d * std::sqrt(solver.eigenvalues()(1));
  const double semi_minor = kConfidence95Scale2d * std::sqrt(solver.eigenvalues()(0));
  int ellipses = 0, zones = 0;
  for (const json& line : target["lines"]) {
    EXPECT_EQ(line["type"], 1) << "LINE_LOOP";
    ASSERT_EQ(line["points"].size(), static_cast<std::size_t>(kSceneLoopPoints));
    bool on_ellipse = true, on_zone = true;
    double nearest = INFINITY, farthest = 0.0;
    for (const json& point : line["points"]) {
      const Eigen::Vector3d p = pointOf(point);
      EXPECT_EQ(p.z(), centre.z()) << "at the estimate's height";
      const Eigen::Vector2d d = p.head<2>() - centre.head<2>();
      // On the 95% ellipse: Mahalanobis distance 2.4477.
      on_ellipse = on_ellipse && std::abs(d.dot(covariance.inverse() * d) -
                                          std::pow(kConfidence95Scale2d, 2)) < 1e-9;
      on_zone = on_zone && std::abs(d.norm() - 25.0) < 1e-9;
      nearest = std::min(nearest, d.norm());
      farthest = std::max(farthest, d.norm());
    }
    if (on_ellipse) {
      ++ellipses;
      // Its first point ends the major axis, the one a quarter on the minor axis.
      EXPECT_NEAR(farthest, semi_major, 1e-9);
      EXPECT_NEAR(nearest, semi_minor, 1e-9);
      const Eigen::Vector3d first = pointOf(line["points"][0]);
      EXPECT_NEAR((first - centre).norm(), semi_major, 1e-9);
      const Eigen::Vector3d quarter = pointOf(line["points"][kSceneLoopPoints / 4]);
      EXPECT_NEAR((quarter - centre).norm(), semi_minor, 1e-9);
    }
    zones += on_zone ? 1 : 0;
  }
  EXPECT_EQ(ellipses, 1);
  EXPECT_EQ(zones, 1);
  // Without a covariance (or a zone) the target is its sphere and label alone.
  EXPECT_TRUE(entityOf(sceneUpdateJson(view, 1, 0), "target/2")["lines"].empty());
}

TEST(FoxgloveScene, EveryMessageFitsTheSchemaThatNamesEverySceneEntityField) {
  const json schema = sceneUpdateSchema();
  EXPECT_EQ(schema["title"], kSceneUpdateSchemaName);
  const json& entity = schema["properties"]["entities"]["items"];
  EXPECT_EQ(entity["title"], "foxglove.SceneEntity");
  // Every field foxglove.SceneEntity has (github.com/foxglove/schemas).
  for (const char* field :
       {"timestamp", "frame_id", "id", "lifetime", "frame_locked", "metadata", "arrows", "cubes",
        "spheres", "cylinders", "lines", "triangles", "texts", "models"}) {
    EXPECT_TRUE(entity["properties"].contains(field)) << field;
  }
  const MissionView view = missionAtStepOne();
  for (int step = 0; step <= 2; ++step) {
    EXPECT_EQ(schemaMismatch(sceneUpdateJson(view, step, 42), schema, "scene"), "")
        << "step " << step;
  }
  // The check itself fails a field the schema does not name, and a missing required one.
  json extra = sceneUpdateJson(view, 1, 0);
  extra["entities"][0]["arrows"][0]["colour"] = 1;
  EXPECT_NE(schemaMismatch(extra, schema, "scene"), "");
  json missing = sceneUpdateJson(view, 1, 0);
  missing["entities"][0].erase("frame_id");
  EXPECT_NE(schemaMismatch(missing, schema, "scene"), "");
}

}  // namespace
}  // namespace igmpc::viewer
