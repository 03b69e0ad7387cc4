// SPDX-License-Identifier: Apache-2.0
#include "igmpc/simulation/geolocation_simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "igmpc/core/angles.h"
#include "igmpc/core/error.h"

namespace igmpc {
namespace {

SimulatedUav uav(int id, double x, double y, double altitude, double heading) {
  SimulatedUav result;
  result.id = RobotId(id);
  result.camera.bearing_stddev = 0.02;
  result.camera.elevation_stddev = 0.01;
  result.initial_pose.x = x;
  result.initial_pose.y = y;
  result.initial_pose.altitude = altitude;
  result.initial_pose.heading = heading;
  return result;
}

std::vector<SimulatedTarget> targets() {
  return {{TargetId(0), Eigen::Vector3d(0.0, 0.0, 0.0)},
          {TargetId(1), Eigen::Vector3d(30.0, 10.0, 2.0)},
          {TargetId(2), Eigen::Vector3d(5000.0, 0.0, 0.0)}};  // never in view
}

GeolocationSimulator simulator(double step_seconds, std::uint64_t seed) {
  return GeolocationSimulator({uav(0, -100.0, 0.0, 300.0, 0.0), uav(1, 20.0, -80.0, 350.0, 1.5)},
                              targets(), step_seconds, seed);
}

TEST(GeolocationSimulator, SameSeedGivesTheSameObservations) {
  GeolocationSimulator first = simulator(0.5, 42);
  GeolocationSimulator second = simulator(0.5, 42);
  GeolocationSimulator other_seed = simulator(0.5, 43);
  int observations = 0;
  bool any_difference = false;
  for (int step = 0; step < 30; ++step) {
    const std::vector<double> rolls = {0.1, -0.05};
    first.advance(rolls);
    second.advance(rolls);
    other_seed.advance(rolls);
    const std::vector<CameraObservation> a = first.observe();
    const std::vector<CameraObservation> b = second.observe();
    const std::vector<CameraObservation> c = other_seed.observe();
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.size(), c.size());  // visibility does not depend on the noise
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].step, b[i].step);
      EXPECT_EQ(a[i].robot, b[i].robot);
      EXPECT_EQ(a[i].target, b[i].target);
      EXPECT_EQ(a[i].measurement, b[i].measurement);
      if (a[i].measurement != c[i].measurement) any_difference = true;
    }
    observations += static_cast<int>(a.size());
  }
  EXPECT_GT(observations, 10);
  EXPECT_TRUE(any_difference);
}

TEST(GeolocationSimulator, FliesTheCommandedRollsExactlyAndCountsSteps) {
  GeolocationSimulator simulation = simulator(0.5, 1);
  const UavModel model(UavParameters{});
  UavPose expected = simulation.poses()[1];
  for (int step = 0; step < 5; ++step) {
    simulation.advance({0.0, 0.3});
    expected = model.propagate(expected, 0.3, 0.5);
  }
  EXPECT_EQ(simulation.step(), 5);
  EXPECT_DOUBLE_EQ(simulation.poses()[1].x, expected.x);
  EXPECT_DOUBLE_EQ(simulation.poses()[1].heading, expected.heading);
  EXPECT_DOUBLE_EQ(simulation.poses()[1].roll, 0.3);
  EXPECT_THROW(simulation.advance({0.0}), InvalidArgument);
}

TEST(GeolocationSimulator, ObservesExactlyTheTargetsInView) {
  GeolocationSimulator simulation = simulator(0.5, 3);
  for (int step = 0; step < 20; ++step) {
    simulation.advance({0.05, 0.0});
    const std::vector<CameraObservation> observations = simulation.observe();
    std::size_t visible = 0;
    for (std::size_t i = 0; i < simulation.uavs().size(); ++i) {
      const BearingElevationCamera camera(simulation.uavs()[i].camera);
      for (const SimulatedTarget& target : simulation.targets()) {
        if (camera.visible(simulation.poses()[i], target.position)) ++visible;
      }
    }
    EXPECT_EQ(observations.size(), visible);
    for (const CameraObservation& observation : observations) {
      EXPECT_EQ(observation.step, simulation.step());
      EXPECT_NE(observation.target, TargetId(2));
    }
  }
}

TEST(GeolocationSimulator, MeasurementNoiseHasZeroMeanAndTheConfiguredVariance) {
  // UAVs nearly hover (tiny steps) above the targets, so every step observes them.
  GeolocationSimulator simulation({uav(0, 0.0, 0.0, 300.0, 0.0), uav(1, 20.0, 0.0, 350.0, 2.0)},
                                  targets(), 1e-4, 7);
  std::vector<double> bearing_errors;
  std::vector<double> elevation_errors;
  for (int step = 0; step < 10000; ++step) {
    simulation.advance({0.0, 0.0});
    for (const CameraObservation& observation : simulation.observe()) {
      const int robot = observation.robot.value;
      const BearingElevationCamera camera(simulation.uavs()[robot].camera);
      const Eigen::Vector2d truth = camera.observe(
          simulation.poses()[robot], simulation.targets()[observation.target.value].position);
      bearing_errors.push_back(wrapAngle(observation.measurement(0) - truth(0)));
      elevation_errors.push_back(observation.measurement(1) - truth(1));
    }
  }
  ASSERT_GE(bearing_errors.size(), 30000u);
  const auto check = [](const std::vector<double>& errors, double stddev, const char* name) {
    const double n = static_cast<double>(errors.size());
    double mean = 0.0;
    for (double e : errors) mean += e / n;
    double variance = 0.0;
    for (double e : errors) variance += (e - mean) * (e - mean) / (n - 1.0);
    // Five standard errors: the sample mean's is sigma / sqrt(n), the variance's sigma^2 sqrt(2/n).
    EXPECT_LE(std::abs(mean), 5.0 * stddev / std::sqrt(n)) << name;
    EXPECT_LE(std::abs(variance - stddev * stddev), 5.0 * stddev * stddev * std::sqrt(2.0 / n))
        << name;
  };
  check(bearing_errors, 0.02, "bearing");
  check(elevation_errors, 0.01, "elevation");
  // Bearing and elevation noise are independent.
  const double n = static_cast<double>(bearing_errors.size());
  double correlation = 0.0;
  for (std::size_t i = 0; i < bearing_errors.size(); ++i) {
    correlation += bearing_errors[i] * elevation_errors[i] / (0.02 * 0.01 * n);
  }
  EXPECT_LE(std::abs(correlation), 5.0 / std::sqrt(n));
}

}  // namespace
}  // namespace igmpc
