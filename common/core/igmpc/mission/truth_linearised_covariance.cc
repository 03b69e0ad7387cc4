// SPDX-License-Identifier: Apache-2.0
#include "igmpc/mission/truth_linearised_covariance.h"

#include <cmath>
#include <map>
#include <vector>

#include "igmpc/core/angles.h"
#include "igmpc/estimation/ekf_slam.h"
#include "igmpc/models/unicycle_model.h"
#include "igmpc/sensors/range_bearing_sensor.h"

namespace igmpc {

double truthLinearisedTrc(const SplamMissionConfig& config, const MissionRecord& record) {
  const UnicycleModel motion(config.control_noise);
  const EkfSlam filter(motion, RangeBearingSensor(config.sensor));
  const auto& poses = record.robots.at(0).poses;
  const auto truePose = [&](std::size_t step) {
    return PlanarPose(poses.at(step).at(0), poses.at(step).at(1), poses.at(step).at(2));
  };
  std::map<TargetId, Eigen::Vector2d> truth;
  for (const SimulatedFeature& feature : config.features) truth[feature.id] = feature.position;
  std::vector<std::vector<RangeBearingObservation>> observed(poses.size());
  const RangeBearingSensor sensor(config.sensor);
  for (const ObservationRecord& observation : record.observations) {
    // Noise-free measurements: every innovation is zero, so the mean stays on the truth.
    observed.at(observation.step)
        .push_back({observation.target,
                    sensor.observe(truePose(observation.step), truth.at(observation.target))});
  }
  SlamBelief reference;
  reference.mean = truePose(0);
  reference.covariance = config.initial_covariance;
  reference = filter.update(reference, observed.at(0));
  for (std::size_t step = 1; step < poses.size(); ++step) {
    const PlanarPose from = truePose(step - 1);
    const PlanarPose to = truePose(step);
    // The control that reproduces the true step exactly, so F1 holds the true displacement.
    const UnicycleControl applied{
        (to.head<2>() - from.head<2>()).dot(Eigen::Vector2d(std::cos(from(2)), std::sin(from(2)))) /
            config.step_seconds,
        wrapAngle(to(2) - from(2)) / config.step_seconds};
    reference.mean.head<3>() = from;
    reference = filter.predict(reference, applied, config.step_seconds);
    reference.mean.head<3>() = to;
    reference = filter.update(reference, observed.at(step));
  }
  return reference.covariance.trace() / reference.rows();
}

}  // namespace igmpc
