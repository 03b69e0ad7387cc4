// SPDX-License-Identifier: Apache-2.0
#pragma once

// Seeded geolocation planning instances shared by the refinement tests and the measurement tool.

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "igmpc/core/angles.h"
#include "igmpc/planning/geolocation_planner.h"

namespace igmpc::testing {

/// Everything GeolocationPlanner::plan needs besides the objective and a deadline.
struct RefinementInstance {
  GeolocationPlannerConfig config;
  std::vector<UavPose> poses;
  GeolocationBelief belief;
};

/// A UAV with the paper's camera (+-15 degrees), a 30 degree bank limit and Nw = 3 rolls.
inline PlanningUav paperLikeUav(double roll_rate_limit) {
  UavParameters parameters;
  parameters.speed = 25.0;
  parameters.bank_limit = degreesToRadians(30.0);
  parameters.roll_rate_limit = roll_rate_limit;
  CameraParameters camera;
  camera.half_field_of_view = degreesToRadians(15.0);
  return {UavModel(parameters),
          BearingElevationCamera(camera),
          {0.0, degreesToRadians(-20.0), degreesToRadians(20.0)}};
}

/// 2 UAVs and 3 targets in a 600 m box: targets within 60 m of the origin with 4-12 m
/// horizontal and 5-10 m vertical prior uncertainty; UAV i (at 70 + 20 i m altitude) starts
/// 60-100 m before target i along a random track that passes it 35-75 m to one side, so most
/// instances see something within the horizon. `horizon` is the EETS N (3..5 in the tests).
inline RefinementInstance randomRefinementInstance(std::uint64_t seed, int horizon) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  RefinementInstance instance;
  for (int j = 0; j < 3; ++j) {
    TargetBelief target;
    target.id = TargetId(j);
    target.estimate = Eigen::Vector3d(60.0 * uniform(random), 60.0 * uniform(random), 0.0);
    const double horizontal = 8.0 + 4.0 * uniform(random);
    const double vertical = 7.5 + 2.5 * uniform(random);
    target.information =
        Eigen::Vector3d(1.0 / (horizontal * horizontal), 1.0 / (horizontal * horizontal),
                        1.0 / (vertical * vertical))
            .asDiagonal();
    instance.belief.insert(target);
  }
  for (int i = 0; i < 2; ++i) {
    const double rate = degreesToRadians(uniform(random) > 0.0 ? 25.0 : 45.0);
    instance.config.uavs.push_back(paperLikeUav(rate));
    instance.config.fixed_rolls.push_back(0.0);
    const Eigen::Vector3d& focus = instance.belief.targets()[i].estimate;
    const double track = kPi * uniform(random);
    const double behind = 80.0 + 20.0 * uniform(random);
    const double side = uniform(random);
    const double lateral = (side > 0.0 ? 1.0 : -1.0) * (55.0 + 20.0 * std::abs(side));
    const Eigen::Vector2d along(std::cos(track), std::sin(track));
    const Eigen::Vector2d left(-along.y(), along.x());
    const Eigen::Vector2d start = focus.head<2>() - behind * along + lateral * left;
    UavPose pose;
    pose.x = start.x();
    pose.y = start.y();
    pose.altitude = 70.0 + 20.0 * i;
    pose.heading = track;
    pose.roll = degreesToRadians(20.0) * std::round(uniform(random));
    instance.poses.push_back(pose);
  }
  instance.config.area.min_corner = Eigen::Vector2d(-300.0, -300.0);
  instance.config.area.max_corner = Eigen::Vector2d(300.0, 300.0);
  instance.config.safety_distance = 5.0;
  instance.config.step_seconds = 1.0;
  instance.config.arc_samples = 4;
  instance.config.settings.strategy = Strategy::kMpc;
  instance.config.settings.horizon = horizon;
  instance.config.settings.max_doublings = 1;
  instance.config.settings.refine = true;
  return instance;
}

}  // namespace igmpc::testing
