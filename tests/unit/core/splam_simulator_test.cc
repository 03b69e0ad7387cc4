// SPDX-License-Identifier: Apache-2.0
#include "igmpc/simulation/splam_simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "igmpc/core/angles.h"

namespace igmpc {
namespace {

constexpr double kVelocityStddev = 0.05;
constexpr double kTurnRateStddev = 0.03;

RangeBearingParameters sensorParameters() {
  RangeBearingParameters parameters;
  parameters.max_range = 8.0;
  parameters.half_field_of_view = kPi;
  parameters.range_stddev = 0.2;
  parameters.bearing_stddev = 0.02;
  return parameters;
}

SplamSimulator simulator(std::uint64_t seed, double max_range = 8.0) {
  RangeBearingParameters parameters = sensorParameters();
  parameters.max_range = max_range;
  const UnicycleModel motion(
      Eigen::Vector2d(kVelocityStddev * kVelocityStddev, kTurnRateStddev * kTurnRateStddev)
          .asDiagonal());
  std::vector<SimulatedFeature> features = {{TargetId(0), Eigen::Vector2d(2.0, 1.0)},
                                            {TargetId(1), Eigen::Vector2d(-1.0, 3.0)},
                                            {TargetId(2), Eigen::Vector2d(0.5, -2.0)},
                                            {TargetId(3), Eigen::Vector2d(100.0, 100.0)}};
  return SplamSimulator(motion, RangeBearingSensor(parameters), PlanarPose(0.0, 0.0, 0.0), features,
                        0.4, seed);
}

TEST(SplamSimulator, SameSeedGivesTheSamePathAndObservations) {
  SplamSimulator first = simulator(5);
  SplamSimulator second = simulator(5);
  SplamSimulator other_seed = simulator(6);
  const UnicycleControl control{0.3, 0.4};
  bool any_difference = false;
  int observations = 0;
  for (int step = 0; step < 50; ++step) {
    first.advance(control);
    second.advance(control);
    other_seed.advance(control);
    EXPECT_EQ(first.pose(), second.pose());
    if (first.pose() != other_seed.pose()) any_difference = true;
    const std::vector<RangeBearingObservation> a = first.observe();
    const std::vector<RangeBearingObservation> b = second.observe();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].feature, b[i].feature);
      EXPECT_EQ(a[i].measurement, b[i].measurement);
    }
    observations += static_cast<int>(a.size());
  }
  EXPECT_EQ(first.step(), 50);
  EXPECT_GT(observations, 100);
  EXPECT_TRUE(any_difference);
}

TEST(SplamSimulator, ObservesExactlyTheVisibleFeatures) {
  SplamSimulator simulation = simulator(9, 3.0);
  const RangeBearingSensor sensor([] {
    RangeBearingParameters parameters = sensorParameters();
    parameters.max_range = 3.0;
    return parameters;
  }());
  for (int step = 0; step < 40; ++step) {
    simulation.advance({0.3, 0.2});
    const std::vector<RangeBearingObservation> observations = simulation.observe();
    std::vector<TargetId> expected;
    for (const SimulatedFeature& feature : simulation.features()) {
      if (sensor.visible(simulation.pose(), feature.position)) expected.push_back(feature.id);
    }
    ASSERT_EQ(observations.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      EXPECT_EQ(observations[i].feature, expected[i]);
    }
  }
}

double sampleMean(const std::vector<double>& samples) {
  double mean = 0.0;
  for (double s : samples) mean += s / static_cast<double>(samples.size());
  return mean;
}

double sampleVariance(const std::vector<double>& samples) {
  const double mean = sampleMean(samples);
  double variance = 0.0;
  for (double s : samples) variance += (s - mean) * (s - mean);
  return variance / static_cast<double>(samples.size() - 1);
}

/// |mean| within five standard errors of zero, variance within five of sigma^2.
void expectGaussianStatistics(const std::vector<double>& samples, double stddev, const char* name) {
  const double n = static_cast<double>(samples.size());
  EXPECT_LE(std::abs(sampleMean(samples)), 5.0 * stddev / std::sqrt(n)) << name;
  EXPECT_LE(std::abs(sampleVariance(samples) - stddev * stddev),
            5.0 * stddev * stddev * std::sqrt(2.0 / n))
      << name;
}

TEST(SplamSimulator, MeasurementAndMotionNoiseHaveTheConfiguredStatistics) {
  SplamSimulator simulation = simulator(11);
  const RangeBearingSensor sensor(sensorParameters());
  const UnicycleControl control{0.3, 0.1};
  std::vector<double> range_errors;
  std::vector<double> bearing_errors;
  std::vector<double> velocity_noise;
  std::vector<double> turn_rate_noise;
  for (int step = 0; step < 8000; ++step) {
    const PlanarPose before = simulation.pose();
    simulation.advance(control);
    const PlanarPose after = simulation.pose();
    // Invert the Euler step: the travelled distance along the old heading and the heading change.
    const Eigen::Vector2d travelled = after.head<2>() - before.head<2>();
    const Eigen::Vector2d forward(std::cos(before(2)), std::sin(before(2)));
    velocity_noise.push_back(travelled.dot(forward) / 0.4 - control.velocity);
    turn_rate_noise.push_back(wrapAngle(after(2) - before(2)) / 0.4 - control.turn_rate);
    for (const RangeBearingObservation& observation : simulation.observe()) {
      const Eigen::Vector2d truth =
          sensor.observe(after, simulation.features()[observation.feature.value].position);
      range_errors.push_back(observation.measurement(0) - truth(0));
      bearing_errors.push_back(wrapAngle(observation.measurement(1) - truth(1)));
    }
  }
  // The robot circles (radius 3 m) about the origin, so the three near features stay in range.
  ASSERT_GE(range_errors.size(), 20000u);
  expectGaussianStatistics(range_errors, 0.2, "range");
  expectGaussianStatistics(bearing_errors, 0.02, "bearing");
  expectGaussianStatistics(velocity_noise, kVelocityStddev, "velocity");
  expectGaussianStatistics(turn_rate_noise, kTurnRateStddev, "turn rate");
}

}  // namespace
}  // namespace igmpc
