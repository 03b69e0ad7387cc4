// SPDX-License-Identifier: Apache-2.0
// Monte Carlo consistency of the two estimators: over seeded runs, the normalised estimation
// error squared (NEES) e^T P^-1 e of a consistent filter is chi-square distributed with dim(e)
// degrees of freedom, so its average over R independent runs, times R, is chi-square with
// R dim(e) degrees of freedom. Each test checks the average lies in the two-sided 95% interval.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "igmpc/core/angles.h"
#include "igmpc/estimation/ekf_slam.h"
#include "igmpc/estimation/information_filter.h"
#include "igmpc/simulation/geolocation_simulator.h"
#include "igmpc/simulation/splam_simulator.h"

namespace igmpc {
namespace {

constexpr int kRuns = 100;
constexpr double kStandardNormal975 = 1.959963984540054;  // Phi^-1(0.975)

/// Wilson-Hilferty approximation of the chi-square quantile with `dof` degrees of freedom at
/// standard normal quantile `z`: dof (1 - 2/(9 dof) + z sqrt(2/(9 dof)))^3. Its relative error is
/// below 1e-3 from a few hundred degrees of freedom on, far inside the interval's width.
double chiSquareQuantile(double dof, double z) {
  const double a = 2.0 / (9.0 * dof);
  const double cube = 1.0 - a + z * std::sqrt(a);
  return dof * cube * cube * cube;
}

/// The two-sided 95% interval of the average NEES of `runs` runs with `dimension` each.
struct NeesInterval {
  double lower;
  double upper;
};
NeesInterval averageNeesInterval(int runs, int dimension) {
  const double dof = static_cast<double>(runs * dimension);
  return {chiSquareQuantile(dof, -kStandardNormal975) / runs,
          chiSquareQuantile(dof, kStandardNormal975) / runs};
}

TEST(ChiSquareQuantile, WilsonHilfertyMatchesTabulatedQuantiles) {
  // Tabulated: chi2(0.025; 100) = 74.2219, chi2(0.975; 100) = 129.5612,
  // chi2(0.025; 300) = 253.9123, chi2(0.975; 300) = 349.8745.
  EXPECT_NEAR(chiSquareQuantile(100.0, -kStandardNormal975), 74.2219, 0.05);
  EXPECT_NEAR(chiSquareQuantile(100.0, kStandardNormal975), 129.5612, 0.05);
  EXPECT_NEAR(chiSquareQuantile(300.0, -kStandardNormal975), 253.9123, 0.05);
  EXPECT_NEAR(chiSquareQuantile(300.0, kStandardNormal975), 349.8745, 0.05);
}

// ---------------------------------------------------------------------------------------------
// EIF geolocation: three UAVs fly fixed arcs (constant roll) that pass over one ground target at
// the middle of a 30-step run and observe it through GeolocationSimulator.

constexpr int kGeolocationSteps = 30;
constexpr double kGeolocationStepSeconds = 0.2;

std::vector<SimulatedUav> arcsOverTarget(const Eigen::Vector3d& target) {
  struct Arc {
    double altitude, heading, roll;
  };
  const Arc arcs[] = {{300.0, 0.0, 0.03}, {350.0, 2.1, -0.05}, {400.0, -2.1, 0.0}};
  std::vector<SimulatedUav> uavs;
  for (int i = 0; i < 3; ++i) {
    SimulatedUav uav;
    uav.id = RobotId(i);
    UavPose over_target;
    over_target.x = target.x();
    over_target.y = target.y();
    over_target.altitude = arcs[i].altitude;
    over_target.heading = arcs[i].heading;
    over_target.roll = arcs[i].roll;
    // Fly the arc backwards from the pose above the target to where the run starts.
    uav.initial_pose = UavModel(uav.model).propagate(
        over_target, arcs[i].roll, -0.5 * kGeolocationSteps * kGeolocationStepSeconds);
    uavs.push_back(uav);
  }
  return uavs;
}

struct GeolocationRun {
  double nees = 0.0;
  int observations = 0;
};

GeolocationRun runGeolocation(std::uint64_t seed) {
  // The filter's initialisation assumes the target's height is N(ground_height,
  // ground_height_stddev^2); draw the true height from that prior so the assumption holds. (With
  // every target exactly on the plane, the prior's 10 m overstates the height error, which is then
  // zero, and the average NEES drops to about 2.75: conservative, not inconsistent.)
  const TargetInitialisation settings;
  std::mt19937_64 height_random(seed ^ 0x9e3779b97f4a7c15ULL);
  const double height =
      settings.ground_height +
      settings.ground_height_stddev * std::normal_distribution<double>(0.0, 1.0)(height_random);
  const Eigen::Vector3d truth(40.0, -25.0, height);
  const TargetId id(0);
  const std::vector<SimulatedUav> uavs = arcsOverTarget(truth);
  GeolocationSimulator simulation(uavs, {{id, truth}}, kGeolocationStepSeconds, seed);
  std::vector<double> rolls;
  for (const SimulatedUav& uav : uavs) rolls.push_back(uav.initial_pose.roll);
  std::vector<BearingElevationCamera> cameras;
  for (const SimulatedUav& uav : uavs) cameras.emplace_back(uav.camera);

  GeolocationRun run;
  GeolocationBelief belief;
  for (int step = 1; step <= kGeolocationSteps; ++step) {
    simulation.advance(rolls);
    std::vector<InformationContribution> contributions;
    for (const CameraObservation& observation : simulation.observe()) {
      ++run.observations;
      const int robot = observation.robot.value;
      const UavPose& pose = simulation.poses()[robot];
      if (!belief.contains(id)) {
        belief.insert(InformationFilter::initialise(cameras[robot], id, pose,
                                                    observation.measurement, settings));
        continue;
      }
      contributions.push_back(InformationFilter::contribution(
          cameras[robot], observation.robot, step, pose, belief.at(id), observation.measurement));
    }
    belief = InformationFilter::fuse(belief, contributions);
  }
  if (!belief.contains(id)) return run;
  const TargetBelief& target = belief.at(id);
  const Eigen::Vector3d error = target.estimate - truth;
  run.nees = error.dot(target.information * error);
  return run;
}

TEST(FilterConsistency, InformationFilterNeesOfTheFinalTargetEstimateIsChiSquare) {
  double total = 0.0;
  for (int run = 0; run < kRuns; ++run) {
    const GeolocationRun result = runGeolocation(1000 + run);
    ASSERT_GE(result.observations, 40) << "run " << run << ": the arcs must see the target";
    total += result.nees;
  }
  const double average = total / kRuns;
  const NeesInterval interval = averageNeesInterval(kRuns, 3);
  RecordProperty("average_nees", std::to_string(average));
  EXPECT_GE(average, interval.lower);
  EXPECT_LE(average, interval.upper);
}

// ---------------------------------------------------------------------------------------------
// EKF-SLAM: a unicycle drives an arc past five features for 60 steps through SplamSimulator,
// with moderate noise (sigma_v = 0.05 m/s, sigma_w = 2 deg/s, sigma_r = 0.1 m, sigma_b = 1 deg).
// The start pose defines the map frame, so its covariance is zero. Longer runs or larger noise
// make EKF-SLAM optimistic, as is known (its Jacobians are evaluated at estimates that drift
// apart, which creates heading information the measurements do not hold): the average NEES is
// about 5.4 after 500 steps, and 11 after 60 steps with three times the motion noise, while dead
// reckoning alone stays near 3.1. This test keeps to the regime where the EKF is consistent.

constexpr int kSlamSteps = 60;
constexpr double kSlamStepSeconds = 0.4;

struct SlamRun {
  double nees = 0.0;
  int mapped = 0;
};

SlamRun runSlam(std::uint64_t seed) {
  const UnicycleModel motion(Eigen::Vector2d(0.05 * 0.05, 0.035 * 0.035).asDiagonal());
  RangeBearingParameters sensor;
  sensor.max_range = 6.0;
  sensor.half_field_of_view = kPi;
  sensor.range_stddev = 0.1;
  sensor.bearing_stddev = 0.0175;
  const EkfSlam filter(motion, RangeBearingSensor(sensor));
  const std::vector<SimulatedFeature> features = {{TargetId(0), Eigen::Vector2d(2.0, 1.0)},
                                                  {TargetId(1), Eigen::Vector2d(4.0, 4.0)},
                                                  {TargetId(2), Eigen::Vector2d(0.5, 5.5)},
                                                  {TargetId(3), Eigen::Vector2d(-2.0, 2.0)},
                                                  {TargetId(4), Eigen::Vector2d(1.0, 3.0)}};
  const PlanarPose start(0.0, 0.0, 0.0);
  SplamSimulator simulation(motion, RangeBearingSensor(sensor), start, features, kSlamStepSeconds,
                            seed);
  const UnicycleControl control{0.5, 0.15};

  SlamBelief belief;
  belief.mean = start;
  belief.covariance = Eigen::Matrix3d::Zero();  // the start pose defines the map frame
  belief = filter.update(belief, simulation.observe());
  for (int step = 1; step <= kSlamSteps; ++step) {
    simulation.advance(control);
    belief = filter.predict(belief, control, kSlamStepSeconds);
    belief = filter.update(belief, simulation.observe());
  }
  Eigen::Vector3d error = simulation.pose() - belief.pose();
  error(2) = wrapAngle(error(2));
  SlamRun run;
  run.nees = error.dot(belief.covariance.topLeftCorner<3, 3>().ldlt().solve(error));
  run.mapped = static_cast<int>(belief.features.size());
  return run;
}

TEST(FilterConsistency, EkfSlamNeesOfTheRobotPoseIsChiSquare) {
  double total = 0.0;
  for (int run = 0; run < kRuns; ++run) {
    const SlamRun result = runSlam(2000 + run);
    ASSERT_EQ(result.mapped, 5) << "run " << run << ": every feature must be mapped";
    total += result.nees;
  }
  const double average = total / kRuns;
  const NeesInterval interval = averageNeesInterval(kRuns, 3);
  RecordProperty("average_nees", std::to_string(average));
  EXPECT_GE(average, interval.lower);
  EXPECT_LE(average, interval.upper);
}

}  // namespace
}  // namespace igmpc
