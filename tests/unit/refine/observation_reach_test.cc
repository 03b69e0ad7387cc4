// SPDX-License-Identifier: Apache-2.0
// The refiner's skip rule (observation_reach.h) against brute force: roll sequences over a grid
// of the whole bank range and random ones, rolled out with every hard constraint.
#include "igmpc/refine/observation_reach.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

#include "igmpc/core/angles.h"
#include "igmpc/core/error.h"

namespace igmpc {
namespace {

const Objective kMinEig(Measure::kMinEigenvalue, MatrixKind::kInformation);

/// One UAV and `targets` targets around it, with zones from the priors plus a safety distance
/// drawn up to 150 m (so that many footprints lie inside their own target's zone).
GeolocationPrediction randomReachInstance(std::mt19937_64& random, int targets) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  UavParameters parameters;
  parameters.speed = 15.0 + 15.0 * uniform(random);
  parameters.bank_limit = degreesToRadians(15.0 + 30.0 * uniform(random));
  parameters.roll_rate_limit = degreesToRadians(10.0 + 40.0 * uniform(random));
  CameraParameters camera;
  camera.half_field_of_view = degreesToRadians(10.0 + 20.0 * uniform(random));
  UavPose pose;
  pose.altitude = 50.0 + 100.0 * uniform(random);
  pose.heading = 2.0 * kPi * uniform(random);
  pose.roll = parameters.bank_limit * (2.0 * uniform(random) - 1.0);
  const double safety = 150.0 * uniform(random);
  std::vector<TargetBelief> beliefs;
  std::vector<NoGoZone> zones;
  for (int j = 0; j < targets; ++j) {
    TargetBelief target;
    target.id = TargetId(j);
    const double distance = 250.0 * uniform(random);
    const double bearing = 2.0 * kPi * uniform(random);
    target.estimate = Eigen::Vector3d(distance * std::cos(bearing), distance * std::sin(bearing),
                                      10.0 * uniform(random));
    const double stddev = 2.0 + 8.0 * uniform(random);
    target.information =
        Eigen::Vector3d(1.0 / (stddev * stddev), 1.0 / (stddev * stddev), 0.04).asDiagonal();
    zones.push_back(NoGoZone::fromCovariance(target.id, target.estimate.head<2>(),
                                             target.covariance().topLeftCorner<2, 2>(), safety));
    beliefs.push_back(target);
  }
  return GeolocationPrediction({{UavModel(parameters), BearingElevationCamera(camera), {0.0}}},
                               {pose}, GeolocationBelief(std::move(beliefs)),
                               SafeRegion(WorkingArea(), std::move(zones)), kMinEig, 1.0, 4);
}

/// Roll sequences of `steps` steps: every sequence over five rolls spanning the bank range, and
/// `random_count` uniform ones (inadmissible roll rates are rejected by the rollout).
std::vector<std::vector<std::vector<double>>> rollSequences(const GeolocationPrediction& problem,
                                                            int steps, int random_count,
                                                            std::mt19937_64& random) {
  const double bank = problem.uavs()[0].model.parameters().bank_limit;
  const std::vector<double> grid{-bank, -0.5 * bank, 0.0, 0.5 * bank, bank};
  std::vector<std::vector<std::vector<double>>> sequences;
  std::vector<int> digits(steps, 0);
  while (true) {
    std::vector<std::vector<double>> controls;
    for (int digit : digits) controls.push_back({grid[digit]});
    sequences.push_back(std::move(controls));
    int d = steps - 1;
    while (d >= 0 && ++digits[d] == static_cast<int>(grid.size())) digits[d--] = 0;
    if (d < 0) break;
  }
  std::uniform_real_distribution<double> roll(-bank, bank);
  for (int k = 0; k < random_count; ++k) {
    std::vector<std::vector<double>> controls;
    for (int t = 0; t < steps; ++t) controls.push_back({roll(random)});
    sequences.push_back(std::move(controls));
  }
  return sequences;
}

/// The problem with target `target` alone as the belief (its zone and all others kept), so a
/// rollout's observation count is the count of that target's observations.
GeolocationPrediction targetAlone(const GeolocationPrediction& problem, int target) {
  TargetBelief belief;
  belief.id = TargetId(target);
  belief.estimate = problem.estimates()[target];
  belief.information = problem.root().information[target];
  return GeolocationPrediction(problem.uavs(), problem.root().poses, GeolocationBelief({belief}),
                               problem.safeRegion(), kMinEig, problem.stepSeconds(),
                               problem.arcSamples());
}

/// The same problem without any no-go zone.
GeolocationPrediction withoutZones(const GeolocationPrediction& problem) {
  return GeolocationPrediction(problem.uavs(), problem.root().poses, problem.rootBelief(),
                               SafeRegion(problem.safeRegion().area(), {}), kMinEig,
                               problem.stepSeconds(), problem.arcSamples());
}

TEST(ObservationReach, NeverDeniesAnObservationBruteForceFinds) {
  std::mt19937_64 random(2718);
  int denied = 0, denied_by_zone = 0, observed = 0, allowed_but_unseen = 0, cases = 0;
  for (int instance = 0; instance < 150; ++instance) {
    const GeolocationPrediction problem = randomReachInstance(random, 2);
    const int steps = 1 + instance % 5;
    const auto sequences = rollSequences(problem, steps, 300, random);
    for (int j = 0; j < problem.targetCount(); ++j) {
      ++cases;
      const GeolocationPrediction alone = targetAlone(problem, j);
      bool seen = false;
      for (const auto& controls : sequences) {
        const auto node = alone.rollout(controls);
        if (node && node->observations > 0) {
          seen = true;
          break;
        }
      }
      const bool may = mayObserve(problem, 0, j, steps);
      EXPECT_TRUE(may || !seen) << "instance " << instance << " target " << j;
      observed += seen ? 1 : 0;
      if (!may) {
        ++denied;
        denied_by_zone += mayObserve(withoutZones(problem), 0, j, steps) ? 1 : 0;
      }
      allowed_but_unseen += may && !seen ? 1 : 0;
    }
  }
  std::cout << "[ measured ] " << cases << " (UAV, target) cases: brute force observed " << observed
            << ", the rule denied " << denied << " (" << denied_by_zone
            << " of them only because of a zone), allowed but never seen " << allowed_but_unseen
            << "\n";
  // Not vacuous: the rule denies both far targets and near ones hidden by their zone, and brute
  // force sees some targets.
  EXPECT_GT(denied - denied_by_zone, 10);
  EXPECT_GT(denied_by_zone, 10);
  EXPECT_GT(observed, 10);
}

/// Three targets with equal priors (a min-eig plateau); the first `hidden` of them behind zones
/// wider than the camera's footprint, the others with small zones near the UAV's track.
GeolocationPrediction plateauInstance(int hidden) {
  UavParameters parameters;
  parameters.speed = 25.0;
  parameters.bank_limit = degreesToRadians(20.0);
  parameters.roll_rate_limit = degreesToRadians(15.0);
  CameraParameters camera;  // +-15 degrees: footprint 80 m tan(35 deg) = 56 m
  UavPose pose;             // flying east below the first zone, whose edge it passes 25 m off
  pose.y = -60.0;
  pose.altitude = 80.0;
  std::vector<TargetBelief> beliefs;
  std::vector<NoGoZone> zones;
  for (int j = 0; j < 3; ++j) {
    TargetBelief target;
    target.id = TargetId(j);
    target.estimate = Eigen::Vector3d(70.0 + 40.0 * j, j % 2 == 0 ? 25.0 : -25.0, 0.0);
    target.information = Eigen::Matrix3d::Identity() / 100.0;
    beliefs.push_back(target);
    NoGoZone zone;
    zone.feature = target.id;
    zone.centre = target.estimate.head<2>();
    zone.radius = j < hidden ? 60.0 : 5.0;
    zones.push_back(zone);
  }
  return GeolocationPrediction({{UavModel(parameters), BearingElevationCamera(camera), {0.0}}},
                               {pose}, GeolocationBelief(std::move(beliefs)),
                               SafeRegion(WorkingArea(), std::move(zones)), kMinEig, 1.0, 4);
}

TEST(ObservationReach, SkipsThePlateauExactlyWhenATiedTargetIsHidden) {
  std::mt19937_64 random(31);
  for (int hidden : {0, 1, 3}) {
    const GeolocationPrediction problem = plateauInstance(hidden);
    const int steps = 5;
    const double seed = problem.score(problem.root());  // nothing seen: the plateau's value
    double best = -std::numeric_limits<double>::infinity();
    int seeing = 0;
    for (const auto& controls : rollSequences(problem, steps, 2000, random)) {
      const auto node = problem.rollout(controls);
      if (!node) continue;
      best = std::max(best, problem.score(*node));
      seeing += node->observations > 0 ? 1 : 0;
    }
    if (hidden < 3) {
      EXPECT_GT(seeing, 0) << hidden << " hidden";  // those in view are seen
    }
    const bool skip = noPlanCanExceed(problem, steps, seed);
    EXPECT_EQ(skip, hidden > 0) << hidden << " hidden";
    if (skip) {
      EXPECT_LE(best, seed) << hidden << " hidden";
    }
  }
}

TEST(ObservationReach, SkipsOnlyWhenNoPlanCanBeatTheSeedOnRandomTeams) {
  // Two UAVs, three targets; the seed is the root's score (what a plan that sees nothing keeps)
  // or the best brute-force score. Whenever the rule says no plan can exceed it, none does.
  std::mt19937_64 random(99);
  int skipped = 0, instances = 0;
  for (int instance = 0; instance < 60; ++instance) {
    const GeolocationPrediction one = randomReachInstance(random, 3);
    const GeolocationPrediction other = randomReachInstance(random, 3);
    // The first instance's targets and zones, with both UAVs.
    std::vector<PlanningUav> uavs{one.uavs()[0], other.uavs()[0]};
    std::vector<UavPose> poses{one.root().poses[0], other.root().poses[0]};
    poses[1].x += 80.0;
    const GeolocationPrediction problem(uavs, poses, one.rootBelief(), one.safeRegion(), kMinEig,
                                        1.0, 4);
    const int steps = 1 + instance % 4;
    const double bank0 = uavs[0].model.parameters().bank_limit;
    const double bank1 = uavs[1].model.parameters().bank_limit;
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    double best = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < 1500; ++k) {
      std::vector<std::vector<double>> controls;
      for (int t = 0; t < steps; ++t)
        controls.push_back({bank0 * unit(random), bank1 * unit(random)});
      if (const auto node = problem.rollout(controls)) best = std::max(best, problem.score(*node));
    }
    ++instances;
    for (double seed : {problem.score(problem.root()), best}) {
      if (!noPlanCanExceed(problem, steps, seed)) continue;
      ++skipped;
      EXPECT_LE(best, seed) << "instance " << instance;
    }
  }
  std::cout << "[ measured ] " << instances << " two-UAV instances: skipped " << skipped << " of "
            << 2 * instances << " seeds\n";
  EXPECT_GT(skipped, 5);
}

TEST(ObservationReach, OnlyTheMinimumEigenvalueOfInformationIsJudged) {
  const GeolocationPrediction hidden = plateauInstance(3);
  const GeolocationPrediction trace(hidden.uavs(), hidden.root().poses, GeolocationBelief(),
                                    hidden.safeRegion(),
                                    Objective(Measure::kTrace, MatrixKind::kInformation), 1.0, 4);
  EXPECT_TRUE(noPlanCanExceed(hidden, 5, hidden.score(hidden.root())));
  EXPECT_FALSE(noPlanCanExceed(trace, 5, 0.0));
  EXPECT_THROW(mayObserve(hidden, 1, 0, 5), InvalidArgument);
}

}  // namespace
}  // namespace igmpc
