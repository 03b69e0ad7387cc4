// SPDX-License-Identifier: Apache-2.0
#include "igmpc/planning/splam_prediction.h"

#include <gtest/gtest.h>

#include <array>
#include <optional>
#include <random>
#include <vector>

#include "planning_test_instances.h"

namespace igmpc {
namespace {

struct SplamReference {
  PlanarPose pose;
  Eigen::MatrixXd covariance;
  int observations = 0;
};

/// The prediction through EkfSlam's own in-place covariance steps: what the allocation-free
/// expand() must reproduce to round-off.
std::optional<SplamReference> referenceRollout(const EkfSlam& filter, const SlamBelief& belief,
                                               const SafeRegion& region,
                                               const std::vector<UnicycleControl>& controls,
                                               double step_seconds) {
  SplamReference state{belief.pose(), belief.covariance, 0};
  for (const UnicycleControl& control : controls) {
    const PlanarPose next = filter.motion().propagate(state.pose, control, step_seconds);
    const std::array<Eigen::Vector2d, 2> segment{state.pose.head<2>(), next.head<2>()};
    if (!region.containsPath(segment)) return std::nullopt;
    filter.predictCovarianceInPlace(state.pose, control, step_seconds, &state.covariance);
    state.pose = next;
    for (int k = 0; k < static_cast<int>(belief.features.size()); ++k) {
      if (!filter.sensor().visible(next, belief.feature(k))) continue;
      filter.updateCovarianceInPlace(next, belief.feature(k), k, &state.covariance);
      ++state.observations;
    }
  }
  return state;
}

TEST(SplamPrediction, ExpandMatchesTheFiltersCovarianceStepsToRoundOff) {
  std::mt19937_64 random(55);
  std::uniform_int_distribution<int> option(0, 2);
  const EkfSlam filter = testing::splamFilter(5.0);
  int compared = 0, observed = 0;
  for (int instance = 0; instance < 40; ++instance) {
    SCOPED_TRACE(instance);
    const SlamBelief belief = testing::randomSlamBelief(random, 2 + instance % 12);
    const SafeRegion region = testing::splamSafeRegion(belief, 0.2);
    const SplamPrediction problem(filter, belief, testing::splamOptions(), region,
                                  Objective(Measure::kTracePerRow, MatrixKind::kCovariance), 0.4);
    for (int sample = 0; sample < 5; ++sample) {
      std::vector<UnicycleControl> controls;
      std::vector<std::vector<UnicycleControl>> joints;
      for (int t = 0; t < 6; ++t) {
        controls.push_back(testing::splamOptions()[option(random)]);
        joints.push_back({controls.back()});
      }
      const auto expected = referenceRollout(filter, belief, region, controls, 0.4);
      const auto actual = problem.rollout(joints);
      ASSERT_EQ(expected.has_value(), actual.has_value());
      if (!expected) continue;
      ++compared;
      observed += expected->observations > 0 ? 1 : 0;
      EXPECT_EQ(actual->pose, expected->pose);
      EXPECT_EQ(actual->observations, expected->observations);
      EXPECT_LE((actual->covariance - expected->covariance).norm(),
                1e-12 * expected->covariance.norm());
      EXPECT_NEAR(problem.value(*actual), problem.objective().value(expected->covariance),
                  1e-12 * std::abs(problem.value(*actual)));
    }
  }
  EXPECT_GT(compared, 50);
  EXPECT_GT(observed, 30);
}

TEST(SplamPrediction, CovarianceStaysSymmetric) {
  std::mt19937_64 random(3);
  const EkfSlam filter = testing::splamFilter(5.0);
  const SlamBelief belief = testing::randomSlamBelief(random, 8);
  WorkingArea area;
  area.min_corner = Eigen::Vector2d(0.0, 0.0);
  area.max_corner = Eigen::Vector2d(20.0, 20.0);
  const SplamPrediction problem(filter, belief, testing::splamOptions(), SafeRegion(area, {}),
                                Objective(Measure::kTracePerRow, MatrixKind::kCovariance), 0.4);
  SplamPrediction::Node node = problem.root(), next;
  int steps = 0;
  for (int t = 0; t < 10; ++t) {
    bool moved = false;
    for (const UnicycleControl& control : testing::splamOptions()) {
      if (!problem.expand(node, std::span(&control, 1), 1, &next)) continue;
      node = next;
      moved = true;
      break;
    }
    if (!moved) break;
    ++steps;
  }
  ASSERT_GT(steps, 3);
  EXPECT_GT(node.observations, 0);
  EXPECT_LE((node.covariance - node.covariance.transpose()).norm(), 1e-14 * node.covariance.norm());
}

}  // namespace
}  // namespace igmpc
