// SPDX-License-Identifier: Apache-2.0
#include "igmpc/planning/geolocation_prediction.h"

#include <gtest/gtest.h>

#include <array>
#include <optional>
#include <random>
#include <vector>

#include "igmpc/core/angles.h"
#include "igmpc/core/symmetric_eigen3.h"
#include "planning_test_instances.h"
#include "search_instances.h"

namespace igmpc {
namespace {

/// The prediction written the direct way (one propagation per sub-sample, cameraAxes from the
/// heading, BearingElevationCamera::information, SafeRegion::containsPath): what the cheaper
/// expand() must reproduce to round-off.
struct GeolocationReference {
  std::vector<UavPose> poses;
  std::vector<Eigen::Matrix3d> information;
  int observations = 0;
};

std::optional<GeolocationReference> referenceRollout(
    const GeolocationPrediction& problem, const std::vector<std::vector<double>>& controls) {
  GeolocationReference state{problem.root().poses, problem.root().information, 0};
  for (const std::vector<double>& joint : controls) {
    for (int i = 0; i < problem.robotCount(); ++i) {
      const PlanningUav& uav = problem.uavs()[i];
      UavPose& pose = state.poses[i];
      if (!uav.model.admissible(pose, joint[i])) return std::nullopt;
      std::vector<Eigen::Vector2d> arc{Eigen::Vector2d(pose.x, pose.y)};
      UavPose sample;
      for (int s = 1; s <= problem.arcSamples(); ++s) {
        sample =
            uav.model.propagate(pose, joint[i], problem.stepSeconds() * s / problem.arcSamples());
        arc.emplace_back(sample.x, sample.y);
      }
      // The arc bulges beyond its chords by the sagitta R (1 - cos(t / 2)) of a sub-arc
      // sweeping t: zones are checked widened, and the area narrowed, by it.
      // (As 2 R sin^2(t / 4), with R = sub-arc length / t, the library's rounding.)
      const double sub_swept =
          std::abs(uav.model.turnRate(joint[i]) * problem.stepSeconds()) / problem.arcSamples();
      const double sub_length =
          uav.model.parameters().speed * problem.stepSeconds() / problem.arcSamples();
      const double quarter = std::sin(0.25 * sub_swept);
      const double bulge = sub_swept > 0.0 ? sub_length / sub_swept * 2.0 * quarter * quarter : 0.0;
      std::vector<NoGoZone> zones = problem.safeRegion().zones();
      for (NoGoZone& zone : zones) {
        if (!zone.contains(arc.front())) zone.radius += bulge;
      }
      WorkingArea narrowed = problem.safeRegion().area();
      narrowed.min_corner.array() += bulge;
      narrowed.max_corner.array() -= bulge;
      for (std::size_t k = 1; k < arc.size(); ++k) {
        if (!narrowed.contains(arc[k])) return std::nullopt;
      }
      if (!SafeRegion(WorkingArea{}, zones).containsPath(arc)) return std::nullopt;
      if (!problem.safeRegion().area().contains(arc.front())) return std::nullopt;
      pose = sample;
      const Eigen::Matrix3d axes = cameraAxes(pose.heading, pose.roll);
      for (int j = 0; j < problem.targetCount(); ++j) {
        const Eigen::Vector3d line_of_sight = problem.estimates()[j] - pose.position();
        if (!uav.camera.visible(axes, line_of_sight)) continue;
        state.information[j] += uav.camera.information(axes, line_of_sight);
        ++state.observations;
      }
    }
  }
  return state;
}

TEST(GeolocationPrediction, ExpandMatchesTheDirectPredictionToRoundOff) {
  std::mt19937_64 random(123);
  std::uniform_int_distribution<int> option(0, 2);
  int compared = 0, infeasible = 0, observed = 0;
  for (int instance = 0; instance < 80; ++instance) {
    SCOPED_TRACE(instance);
    const int uavs = 1 + instance % 3;
    const auto problem = instance % 2 == 0 ? testing::randomGeolocationInstance(random, uavs, 3)
                                           : testing::spreadGeolocationInstance(
                                                 random, uavs, 3, Measure::kMinEigenvalue);
    for (int sample = 0; sample < 10; ++sample) {
      std::vector<std::vector<double>> controls;
      for (int t = 0; t < 8; ++t) {
        std::vector<double> joint;
        for (int i = 0; i < uavs; ++i) joint.push_back(problem.options(i)[option(random)]);
        controls.push_back(joint);
      }
      const auto expected = referenceRollout(problem, controls);
      const auto actual = problem.rollout(controls);
      ASSERT_EQ(expected.has_value(), actual.has_value());
      if (!expected) {
        ++infeasible;
        continue;
      }
      ++compared;
      for (int i = 0; i < uavs; ++i) {
        EXPECT_NEAR(actual->poses[i].x, expected->poses[i].x,
                    1e-12 * (1.0 + std::abs(expected->poses[i].x)));
        EXPECT_NEAR(actual->poses[i].y, expected->poses[i].y,
                    1e-12 * (1.0 + std::abs(expected->poses[i].y)));
        EXPECT_EQ(actual->poses[i].heading, expected->poses[i].heading);
        EXPECT_EQ(actual->poses[i].roll, expected->poses[i].roll);
      }
      EXPECT_EQ(actual->observations, expected->observations);
      observed += expected->observations > 0 ? 1 : 0;
      for (int j = 0; j < problem.targetCount(); ++j) {
        const double scale = expected->information[j].norm();
        EXPECT_LE((actual->information[j] - expected->information[j]).norm(), 1e-12 * scale);
      }
    }
  }
  EXPECT_GT(compared, 200);
  EXPECT_GT(infeasible, 10);
  EXPECT_GT(observed, 100);
}

TEST(GeolocationPrediction, RollsOutRollsThatAreNotOptions) {
  // The refiner rolls out continuous rolls: they must be flown as exactly as the options.
  std::mt19937_64 random(6);
  std::uniform_real_distribution<double> roll(-0.5, 0.5);
  int compared = 0;
  for (int instance = 0; instance < 30; ++instance) {
    const auto problem = testing::randomGeolocationInstance(random, 2, 3);
    std::vector<std::vector<double>> controls;
    for (int t = 0; t < 5; ++t) controls.push_back({roll(random), roll(random)});
    const auto expected = referenceRollout(problem, controls);
    const auto actual = problem.rollout(controls);
    ASSERT_EQ(expected.has_value(), actual.has_value());
    if (!expected) continue;
    ++compared;
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(actual->poses[i].x, expected->poses[i].x, 1e-9);
      EXPECT_EQ(actual->poses[i].heading, expected->poses[i].heading);
    }
    for (int j = 0; j < 3; ++j) {
      EXPECT_LE((actual->information[j] - expected->information[j]).norm(),
                1e-12 * expected->information[j].norm());
    }
  }
  EXPECT_GT(compared, 5);
}

TEST(GeolocationPrediction, CachedEigenvaluesGiveTheObjectivesValue) {
  std::mt19937_64 random(8);
  for (Measure measure : {Measure::kMinEigenvalue, Measure::kMaxEigenvalue}) {
    const auto problem = testing::randomGeolocationInstance(random, 2, 3, measure);
    const auto tables = problem.searchTables(2, 1);
    GeolocationPrediction::Node child, grandchild;
    for (int a = 0; a < 9; ++a) {
      const int first[2] = {a / 3, a % 3};
      if (!tables.expand(problem.root(), 0, first, &child)) continue;
      ASSERT_EQ(child.eigenvalues.size(), 3u);
      for (int j = 0; j < 3; ++j) {
        EXPECT_EQ(child.eigenvalues[j], symmetricEigenvalues3(child.information[j]));
      }
      EXPECT_EQ(problem.value(child),
                problem.objective().value(std::span<const Eigen::Matrix3d>(child.information)));
      const int second[2] = {first[0] * 3 + 2, first[1] * 3 + 1};
      if (!tables.expand(child, 1, second, &grandchild)) continue;
      EXPECT_EQ(
          problem.value(grandchild),
          problem.objective().value(std::span<const Eigen::Matrix3d>(grandchild.information)));
    }
  }
}

TEST(GeolocationPrediction, SearchTablesNeedAPositiveShape) {
  std::mt19937_64 random(1);
  const auto problem = testing::randomGeolocationInstance(random, 1, 1);
  EXPECT_THROW(problem.searchTables(0, 1), InvalidArgument);
  EXPECT_THROW(problem.searchTables(2, 0), InvalidArgument);
}

}  // namespace
}  // namespace igmpc
