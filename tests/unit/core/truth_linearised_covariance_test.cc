// SPDX-License-Identifier: Apache-2.0
#include "igmpc/mission/truth_linearised_covariance.h"

#include <gtest/gtest.h>

#include <vector>

#include "igmpc/core/angles.h"
#include "igmpc/estimation/ekf_slam.h"
#include "igmpc/models/unicycle_model.h"
#include "igmpc/sensors/range_bearing_sensor.h"

namespace igmpc {
namespace {

SplamMissionConfig smallMission() {
  SplamMissionConfig config;
  config.step_seconds = 0.4;
  config.initial_pose = PlanarPose(1.0, 2.0, 0.3);
  config.initial_covariance = Eigen::Vector3d(4e-4, 1e-4, 2e-4).asDiagonal();
  config.control_noise = Eigen::Vector2d(0.03, 1e-3).asDiagonal();
  config.sensor.max_range = 100.0;
  config.sensor.half_field_of_view = kPi;
  config.sensor.range_stddev = 0.1;
  config.sensor.bearing_stddev = 0.02;
  config.features = {{TargetId(0), Eigen::Vector2d(4.0, 3.0)},
                     {TargetId(1), Eigen::Vector2d(-2.0, 5.0)},
                     {TargetId(2), Eigen::Vector2d(3.0, -1.0)}};
  return config;
}

TEST(TruthLinearisedCovariance, EqualsTheEkfWhoseEstimatesAreTheTruth) {
  // Without noise in the world the EKF's mean stays on the truth, so its P is the reference by
  // definition: the replay must rebuild controls, steps and observations exactly.
  const SplamMissionConfig config = smallMission();
  const UnicycleModel motion(config.control_noise);
  const RangeBearingSensor sensor(config.sensor);
  const EkfSlam filter(motion, sensor);
  const std::vector<UnicycleControl> controls = {
      {0.5, 0.0}, {0.5, 0.4}, {0.3, -0.7}, {0.6, 0.2}, {0.5, 0.0}, {0.4, 1.1}, {0.5, -0.3}};

  MissionRecord record;
  record.robots.push_back({});
  PlanarPose pose = config.initial_pose;
  SlamBelief ekf;
  ekf.mean = pose;
  ekf.covariance = config.initial_covariance;
  auto observeAll = [&](int step) {
    std::vector<RangeBearingObservation> observations;
    for (const SimulatedFeature& feature : config.features) {
      // Step 2 misses feature 1: the reference must use what was really observed.
      if (step == 2 && feature.id == TargetId(1)) continue;
      observations.push_back({feature.id, sensor.observe(pose, feature.position)});
      record.observations.push_back({step, RobotId(0), feature.id, {}});
    }
    record.robots[0].poses.push_back({pose(0), pose(1), pose(2)});
    ekf = filter.update(ekf, observations);
  };
  observeAll(0);
  for (std::size_t k = 0; k < controls.size(); ++k) {
    ekf = filter.predict(ekf, controls[k], config.step_seconds);
    pose = motion.propagate(pose, controls[k], config.step_seconds);
    observeAll(static_cast<int>(k) + 1);
  }
  ASSERT_LT((ekf.pose() - pose).norm(), 1e-12);
  EXPECT_NEAR(truthLinearisedTrc(config, record), ekf.covariance.trace() / ekf.rows(), 1e-12);
}

TEST(TruthLinearisedCovariance, FewerObservationsOfTheSameFeaturesLeaveMoreUncertainty) {
  const SplamMissionConfig config = smallMission();
  const UnicycleModel motion(config.control_noise);
  MissionRecord every_step, every_other_step;
  every_step.robots.push_back({});
  every_other_step.robots.push_back({});
  PlanarPose pose = config.initial_pose;
  for (int step = 0; step <= 8; ++step) {
    for (MissionRecord* record : {&every_step, &every_other_step}) {
      record->robots[0].poses.push_back({pose(0), pose(1), pose(2)});
    }
    for (const SimulatedFeature& feature : config.features) {
      every_step.observations.push_back({step, RobotId(0), feature.id, {}});
      if (step % 2 == 0) every_other_step.observations.push_back({step, RobotId(0), feature.id, {}});
    }
    pose = motion.propagate(pose, {0.5, 0.2}, config.step_seconds);
  }
  const double dense = truthLinearisedTrc(config, every_step);
  const double sparse = truthLinearisedTrc(config, every_other_step);
  EXPECT_GT(dense, 0.0);
  EXPECT_GT(sparse, dense * 1.05);
}

}  // namespace
}  // namespace igmpc
