// SPDX-License-Identifier: Apache-2.0
#pragma once

// Random small planning instances shared by the planning tests.

#include <random>
#include <vector>

#include "igmpc/core/angles.h"
#include "igmpc/estimation/ekf_slam.h"
#include "igmpc/planning/geolocation_prediction.h"
#include "igmpc/planning/splam_prediction.h"

namespace igmpc::testing {

/// A geolocation instance: `uavs` UAVs near `targets` targets with random priors and zones.
inline GeolocationPrediction randomGeolocationInstance(
    std::mt19937_64& random, int uavs, int targets,
    Measure measure = Measure::kMinEigenvalue) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<PlanningUav> planning;
  std::vector<UavPose> poses;
  GeolocationBelief belief;
  for (int j = 0; j < targets; ++j) {
    TargetBelief target;
    target.id = TargetId(j);
    target.estimate = Eigen::Vector3d(30.0 * uniform(random), 30.0 * uniform(random), 0.0);
    const double stddev = 4.0 + 3.0 * (1.0 + uniform(random));
    target.information = Eigen::Vector3d(1.0 / (stddev * stddev), 1.0 / (stddev * stddev), 0.04)
                             .asDiagonal();
    belief.insert(target);
  }
  for (int i = 0; i < uavs; ++i) {
    UavParameters parameters;
    parameters.speed = 15.0;
    parameters.bank_limit = degreesToRadians(45.0);
    parameters.roll_rate_limit = degreesToRadians(uniform(random) > 0.0 ? 60.0 : 35.0);
    CameraParameters camera;
    camera.half_field_of_view = degreesToRadians(30.0);  // wide, so views are common
    planning.push_back({UavModel(parameters), BearingElevationCamera(camera),
                        {0.0, degreesToRadians(-30.0), degreesToRadians(30.0)}});
    UavPose pose;
    pose.x = 90.0 * uniform(random);
    pose.y = 90.0 * uniform(random);
    pose.altitude = 60.0 + 20.0 * i;
    pose.heading = kPi * uniform(random);
    pose.roll = degreesToRadians(30.0) * std::round(uniform(random));
    poses.push_back(pose);
  }
  std::vector<NoGoZone> zones;
  for (const TargetBelief& target : belief.targets()) {
    zones.push_back(NoGoZone::fromCovariance(target.id, target.estimate.head<2>(),
                                             target.covariance().topLeftCorner<2, 2>(), 5.0));
  }
  WorkingArea area;
  area.min_corner = Eigen::Vector2d(-200.0, -200.0);
  area.max_corner = Eigen::Vector2d(200.0, 200.0);
  return GeolocationPrediction(std::move(planning), std::move(poses), belief,
                               SafeRegion(area, std::move(zones)),
                               Objective(measure, MatrixKind::kInformation), 1.0, 2);
}

/// A SPLAM filter with an unlimited-FOV sensor of `range` metres.
inline EkfSlam splamFilter(double range) {
  RangeBearingParameters sensor;
  sensor.max_range = range;
  sensor.half_field_of_view = degreesToRadians(60.0);
  return EkfSlam(UnicycleModel(Eigen::Vector2d(0.03, 0.003).asDiagonal()),
                 RangeBearingSensor(sensor));
}

/// A mapped SPLAM belief with `features` features around the robot.
inline SlamBelief randomSlamBelief(std::mt19937_64& random, int features) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  SlamBelief belief;
  const int rows = 3 + 2 * features;
  belief.mean = Eigen::VectorXd::Zero(rows);
  belief.mean.head<3>() << 10.0 + uniform(random), 10.0 + uniform(random), kPi * uniform(random);
  Eigen::MatrixXd root = Eigen::MatrixXd::Random(rows, rows) * 0.05;
  belief.covariance = root * root.transpose() + 0.01 * Eigen::MatrixXd::Identity(rows, rows);
  for (int k = 0; k < features; ++k) {
    belief.features.push_back(TargetId(k));
    belief.mean.segment<2>(3 + 2 * k) =
        belief.mean.head<2>() + Eigen::Vector2d(4.0 * uniform(random), 4.0 * uniform(random));
  }
  return belief;
}

inline SafeRegion splamSafeRegion(const SlamBelief& belief, double safety) {
  std::vector<NoGoZone> zones;
  for (std::size_t k = 0; k < belief.features.size(); ++k) {
    const int row = 3 + 2 * static_cast<int>(k);
    zones.push_back(NoGoZone::fromCovariance(belief.features[k], belief.feature(static_cast<int>(k)),
                                             belief.covariance.block<2, 2>(row, row), safety));
  }
  WorkingArea area;
  area.min_corner = Eigen::Vector2d(0.0, 0.0);
  area.max_corner = Eigen::Vector2d(20.0, 20.0);
  return SafeRegion(area, std::move(zones));
}

inline std::vector<UnicycleControl> splamOptions() {
  return {{0.5, 0.0}, {0.5, degreesToRadians(-25.0)}, {0.5, degreesToRadians(25.0)}};
}

}  // namespace igmpc::testing
